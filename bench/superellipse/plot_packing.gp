# Charts of the superellipse packing grid (gnuplot pngcairo). Run from bench/results:
#   gnuplot ../superellipse/plot_packing.gp
# or, for another grid's results (e.g. the thesis-size one):
#   gnuplot -e "name='superellipse_packing_fullsize'" ../superellipse/plot_packing.gp
# Input: superellipse_packing.csv (written by collect_packing.py): eta, alpha, mu, circularity, particles,
# packing_fraction, coordination_number, coordination_number_exact_geometry, settled, simulated_time_s.
set datafile separator ','
set terminal pngcairo size 1500,480 enhanced font 'DejaVu Sans,11'
if (!exists("name")) name = 'superellipse_packing'
f = name.'.csv'
rows(c1, v1, c2, v2) = sprintf("< awk -F, 'NR > 1 && $%d == %s && $%d == %s' %s | sort -t, -k2,2g", c1, v1, c2, v2, f)
etas = "1.5 2.0 2.5 3.0"
mus = "0.05 0.3 0.5"

set output name.'.png'
set multiplot layout 1,3
set grid
set key bottom left
set title 'Packing fraction vs {/Symbol a}, {/Symbol m} = 0.3 (thesis Figure 7-11a)'
set xlabel 'aspect ratio {/Symbol a}'
set ylabel 'packing fraction'
plot for [e in etas] rows(1, e, 3, "0.3") using 2:6 with linespoints title sprintf('{/Symbol h} = %s', e)
set title 'Packing fraction vs {/Symbol a}, {/Symbol h} = 2.5 (thesis Figure 7-12)'
plot for [m in mus] rows(1, "2.5", 3, m) using 2:6 with linespoints title sprintf('{/Symbol m} = %s', m)
set title 'Mean coordination number, {/Symbol h} = 2 (thesis Figure 7-14)'
set ylabel 'mean coordination number'
set key top right
plot for [m in mus] rows(1, "2.0", 3, m) using 2:7 with linespoints dt 2 title sprintf('{/Symbol h} = 2, {/Symbol m} = %s, table count', m), \
     for [m in mus] rows(1, "2.0", 3, m) using 2:8 with linespoints pt 7 title sprintf('{/Symbol h} = 2, {/Symbol m} = %s, exact count', m)
unset multiplot
