# scaling.png/.svg: total device time against pixel count, and against rays x steps, log-log,
# with the fitted power laws ms = a * x^b. Extra variables, space-separated, one word per data
# block: pnames, pa, pb (scaling_pixels.dat) and rnames, ra, rb (scaling_rays.dat).
load scripts.'/common.gp'
set multiplot layout 1,2 title sprintf("Scaling of the device time (fits: ms = a x^b)\n%s", subtitle)
set logscale xy
set grid xtics ytics mxtics mytics
set key top left
set xlabel 'pixels'
set ylabel 'device ms per frame'
set title 'against resolution'
plot for [i=1:words(pnames)] datadir.'/scaling_pixels.dat' index (i-1) using 1:2 \
       with points pt 7 ps 1.2 lc i title sprintf('%s: b = %.3f', word(pnames, i), real(word(pb, i))), \
     for [i=1:words(pnames)] real(word(pa, i)) * x**real(word(pb, i)) with lines lc i notitle
set xlabel 'rays x steps (default method, full resolution)'
set title 'against rays x steps'
plot for [i=1:words(rnames)] datadir.'/scaling_rays.dat' index (i-1) using 1:2 \
       with points pt 7 ps 1.2 lc i title sprintf('%s: b = %.3f', word(rnames, i), real(word(rb, i))), \
     for [i=1:words(rnames)] real(word(ra, i)) * x**real(word(rb, i)) with lines lc i notitle
unset multiplot
