# pareto.png/.svg: mean RMSE against total device time, one colour per method, the Pareto front
# and the no-AO baseline. Extra variables: methods (space-separated labels, one per data block
# of pareto.dat), noao (the no-AO mean RMSE).
load scripts.'/common.gp'
set title sprintf("Speed against accuracy: mean RMSE over the scenes vs. device time per frame\n%s", subtitle)
set xlabel 'total device ms per frame (log scale)'
set ylabel 'mean RMSE against ground truth'
set logscale x
set grid xtics mxtics ytics
set key outside right top
plot for [i=1:words(methods)] datadir.'/pareto.dat' index (i-1) using 1:2 with points pt 7 ps 1 \
       title word(methods, i), \
     datadir.'/pareto.dat' using 1:2:3 with labels left offset 0.6,0.35 font ',6' tc 'gray30' notitle, \
     datadir.'/front.dat' using 1:2 with lines lw 2 lc 'black' title 'Pareto front', \
     noao with lines dt 2 lw 2 lc 'red' title 'no AO'
