# Figure 7-10a: packing fraction of ellipses (eta = 2) against aspect ratio, one line per lambda and the exact
# solver. Run from bench/results:  gnuplot ../superellipse/plot_phi_lambda.gp   (the reduced bed), or
#   gnuplot -e "name='superellipse_phi_lambda_fullsize'; bed='thesis size: bed about 45 D, 30 D wide'" ../superellipse/plot_phi_lambda.gp
# Input: superellipse_phi_lambda.csv (collect_lambda.py).
set datafile separator ','
set terminal pngcairo size 800,520 enhanced font 'DejaVu Sans,11'
if (!exists("name")) name = 'superellipse_phi_lambda'
if (!exists("bed")) bed = 'bed 12 D, 16 D wide'
set output name.'.png'
f = name.'.csv'
rows(lam) = sprintf("< awk -F, 'NR > 1 && $3 == %s' %s | sort -t, -k2,2g", lam, f)
set title 'Packing fraction of ellipses vs aspect ratio ({/Symbol m} = 0.3, '.bed.', one seed)'
set xlabel 'aspect ratio {/Symbol a}'
set ylabel 'packing fraction'
set key bottom left
set grid
plot rows('0.005') using 2:6 with linespoints pt 7 title '{/Symbol l} = 0.005', \
     rows('0.01') using 2:6 with linespoints pt 5 title '{/Symbol l} = 0.01', \
     rows('0.02') using 2:6 with linespoints pt 9 title '{/Symbol l} = 0.02', \
     rows('0.05') using 2:6 with linespoints pt 11 title '{/Symbol l} = 0.05', \
     rows('0.1') using 2:6 with linespoints pt 13 title '{/Symbol l} = 0.1', \
     rows('0') using 2:6 with points pt 4 ps 2 lw 2 title 'exact solver'
