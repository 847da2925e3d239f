# Shared by the sweep charts: the terminal from `fmt` ('png' or 'svg'), written to `outfile`.
# ssao_sweep passes fmt, outfile, scripts, datadir, device and date with -e.
if (fmt eq 'png') {
  set terminal pngcairo size 1280,800 font 'sans,10' noenhanced
} else {
  set terminal svg size 1280,800 font 'sans,10' noenhanced
}
set output outfile
subtitle = sprintf('%s, %s', device, date)
