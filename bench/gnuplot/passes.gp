# passes.png/.svg: device time of each pass for the presets, stacked. Extra variable: ncol (the
# columns of passes.dat: the preset, then one per pass, with a header row).
load scripts.'/common.gp'
set title sprintf("Device time per pass of the presets\n%s", subtitle)
set ylabel 'device ms per frame'
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.7
set xtics rotate by -30
set grid ytics
set key outside right top
plot for [i=2:ncol] datadir.'/passes.dat' using i:xtic(1) title columnheader(i)
