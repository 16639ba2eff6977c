# Chart of bench/results/superellipse_packing_speed.csv (superellipse_packing_speed): table against exact solver,
# whole packing (CPU time per step) and per contact (pairs of the final bed), one bar group per shape.
# Run from bench/results:  gnuplot ../superellipse/plot_packing_speed.gp
set datafile separator ','
set terminal pngcairo size 1000,560 enhanced font 'DejaVu Sans,11'
set output 'superellipse_packing_speed.png'
f = 'superellipse_packing_speed.csv'
set title 'Fourier table against the exact solver (same bed, same machine): speed-up'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set ylabel 'speed-up (exact time / table time)'
set yrange [0:*]
set grid ytics
set xrange [-0.6:3.6]
set key outside bottom center horizontal maxrows 3 font ',9'
set arrow from graph 0, first 8 to graph 1, first 8 nohead dt 2 lw 2 lc rgb '#aa0000'
set label 'issue target 8x (per contact)' at graph 0.01, first 8.6 tc rgb '#aa0000'
plot f skip 1 using 7:xtic(sprintf('{/Symbol h} = %g, {/Symbol a} = %g', column(1), column(2))) title 'whole packing (CPU per step), vector loop', \
     '' skip 1 using 20 title 'whole packing, one contact at a time', \
     '' skip 1 using 18 title 'per contact vs warm-started exact, vector loop', \
     '' skip 1 using 13 title 'per contact vs warm-started exact, one at a time', \
     '' skip 1 using ($14 / 5) title 'per contact (one at a time) vs cold exact (/5)'
