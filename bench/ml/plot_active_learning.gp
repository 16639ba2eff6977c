# Learning curves of `sievelab learn active` (OUT.csv): held-out error against the number of DEM cases run,
# for the active loop, a maximin design and random designs (mean and range) of the same sizes.
#   gnuplot -e "in='bench/results/active_learning_percolation_reduced_af.csv'; out='docs/results/active_learning_percolation_reduced.png'; ylab='RMSE of Vp (held out)'" bench/ml/plot_active_learning.gp
if (!exists("ylab")) ylab = 'held-out error'
if (!exists("xlab")) xlab = "DEM cases run"
if (!exists("activelab")) activelab = "active learning (GPR variance)"
set terminal pngcairo size 900,560 font ",11"
set output out
set datafile separator ","
if (!exists("keypos")) keypos = "top right"
set key @keypos
set xlabel xlab
set ylabel ylab
set grid
plot in using 1:5:6 skip 1 with filledcurves lc rgb "#d0d0d0" title "random designs (range of repeats)", \
     in using 1:4 skip 1 with linespoints lw 2 lc rgb "#808080" title "random designs (mean)", \
     in using 1:3 skip 1 with linespoints lw 2 lc rgb "#1f77b4" title "maximin design", \
     in using 1:2 skip 1 with linespoints lw 2 lc rgb "#d62728" title activelab
