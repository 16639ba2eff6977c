# Charts of the superellipse benchmarks (gnuplot pngcairo). Run from bench/results:
#   gnuplot ../superellipse/plot_superellipse.gp
# Inputs: superellipse_table_accuracy.csv and superellipse_speed_accuracy.csv (written by the benchmarks).
set datafile separator ','
set terminal pngcairo size 1300,520 enhanced font 'DejaVu Sans,11'
acc = 'superellipse_table_accuracy.csv'
spd = 'superellipse_speed_accuracy.csv'
# Rows of a CSV where column c1 == v1 and column c2 == v2 (numeric), via awk, so that lines join.
rows(f, c1, v1, c2, v2) = sprintf("< awk -F, 'NR > 1 && $%d == %s && $%d == %s' %s", c1, v1, c2, v2, f)
rows_model(f, model, c1, v1, c2, v2) = sprintf("< awk -F, 'NR > 1 && $3 == \"%s\" && $%d == %s && $%d == %s' %s", model, c1, v1, c2, v2, f)
etas = "1.5 2 2.5 3"
sets = "1.5 2 3 5 8"

# Figure 7-6: kept terms against lambda (eta = 1.5, alpha = 2.5) and against alpha (lambda = 0.02).
set output 'superellipse_fig7_6_terms.png'
set multiplot layout 1,2
set title 'Kept terms vs {/Symbol l} ({/Symbol h} = 1.5, {/Symbol a} = 2.5); thesis: about 40 at {/Symbol l} = 0.02'
set logscale x
set xlabel '{/Symbol l}'
set ylabel 'number of kept terms'
set key top right
plot rows(acc, 1, "1.5", 2, "2.5") using 3:4 with linespoints lw 2 pt 7 title 'h_{max}', \
     '' using 3:5 with linespoints lw 2 pt 5 title 'n_{x0}', \
     '' using 3:8 with linespoints lw 2 pt 9 title 'n_{y1}'
unset logscale x
set title 'Kept terms of h_{max} vs {/Symbol a} ({/Symbol l} = 0.02); thesis: < 20 for ellipses with {/Symbol a} < 3'
set xlabel 'aspect ratio {/Symbol a}'
set key top left
plot for [e in etas] rows(acc, 1, e, 3, "0.02") using 2:4 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e, \
     20 with lines dt 2 lc 'black' title '20 terms'
unset multiplot

# Figure 7-8: mean errors at lambda = 0.02 against the exact solver, at the grid nodes.
set output 'superellipse_fig7_8_errors.png'
set multiplot layout 1,2
set title 'Mean error of h_{max} at the nodes ({/Symbol l} = 0.02)'
set xlabel 'aspect ratio {/Symbol a}'
set ylabel 'mean |{/Symbol D}h_{max}| / D'
set key top left
plot for [e in etas] rows(acc, 1, e, 3, "0.02") using 2:10 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e, \
     0.006 with lines dt 2 lc 'black' title 'thesis: below 0.006 D'
set title 'Mean error of n_1 at the nodes ({/Symbol l} = 0.02)'
set ylabel 'mean angle error of n_1 (deg)'
set yrange [0:2.5]
plot for [e in etas] rows(acc, 1, e, 3, "0.02") using 2:12 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e, \
     2 with lines dt 2 lc 'black' title 'thesis: below 2 deg'
unset yrange
unset multiplot

# Speed against accuracy (alpha = 2): error against evaluation time per contact for the table at five lambdas
# (thesis lookup one contact at a time: filled; the same in one vector loop over the pairs: dashed, open squares;
# linearised lookup: dotted, open) and the exact solver (cold, warm start), drawn at the axis floor
# because its error (< 1e-9 D, < 1e-7 deg against the independent reference) is below the scale.
set output 'superellipse_speed_accuracy.png'
set terminal pngcairo size 1400,560 enhanced font 'DejaVu Sans,11'
set multiplot layout 1,2
set logscale xy
set format y '10^{%L}'
set xlabel 'time per contact (ns, same run)'
set key outside bottom center horizontal maxrows 3 font ',9'
set title 'Normal: mean angle error vs time per contact ({/Symbol a} = 2); dashed: vector loop, dotted: linearised'
set ylabel 'mean normal error (deg)'
set yrange [1e-2:30]
plot for [k=1:5] rows_model(spd, "table", 1, word(sets, k), 2, "2") using 6:8 with linespoints lw 2 pt 7 lc k title 'table {/Symbol h} = '.word(sets, k), \
     for [k=1:5] rows_model(spd, "table_batched", 1, word(sets, k), 2, "2") using 6:8 with linespoints lw 2 dt 2 pt 4 lc k notitle, \
     for [k=1:5] rows_model(spd, "table_linearised", 1, word(sets, k), 2, "2") using 6:8 with linespoints lw 1 dt 3 pt 6 lc k notitle, \
     rows_model(spd, "exact_cold", 2, "2", 2, "2") using 6:(1.2e-2) with points pt 5 ps 1.5 lc 'black' title 'exact, cold (at floor)', \
     rows_model(spd, "exact_warm", 2, "2", 2, "2") using 6:(1.2e-2) with points pt 4 ps 1.5 lc 'black' title 'exact, warm start (at floor)'
set title 'Depth d_n: mean error vs time per contact ({/Symbol a} = 2); dashed: vector loop, dotted: linearised'
set ylabel 'mean |{/Symbol D}d_n| / D'
set yrange [1e-5:0.1]
plot for [k=1:5] rows_model(spd, "table", 1, word(sets, k), 2, "2") using 6:7 with linespoints lw 2 pt 7 lc k title 'table {/Symbol h} = '.word(sets, k), \
     for [k=1:5] rows_model(spd, "table_batched", 1, word(sets, k), 2, "2") using 6:7 with linespoints lw 2 dt 2 pt 4 lc k notitle, \
     for [k=1:5] rows_model(spd, "table_linearised", 1, word(sets, k), 2, "2") using 6:7 with linespoints lw 1 dt 3 pt 6 lc k notitle, \
     rows_model(spd, "exact_cold", 2, "2", 2, "2") using 6:(1.2e-5) with points pt 5 ps 1.5 lc 'black' title 'exact, cold (at floor)', \
     rows_model(spd, "exact_warm", 2, "2", 2, "2") using 6:(1.2e-5) with points pt 4 ps 1.5 lc 'black' title 'exact, warm start (at floor)'
unset multiplot
unset logscale
unset yrange
set format y '%g'

# Where the table breaks: mean n1 error and mean h_max error at lambda = 0.02 over eta and alpha, and the worst
# normal error of the world-frame lookup.
set output 'superellipse_where_it_breaks.png'
set terminal pngcairo size 1500,500 enhanced font 'DejaVu Sans,11'
set multiplot layout 1,3
set xlabel 'aspect ratio {/Symbol a}'
set key top left font ',9'
set title 'Mean n_1 error vs exact ({/Symbol l} = 0.02, random angles)'
set ylabel 'mean angle error (deg)'
plot for [e in sets] rows_model(spd, "table", 1, e, 4, "0.02") using 2:11 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e, \
     2 with lines dt 2 lc 'black' title '2 deg'
set title 'Mean h_{max} error vs exact ({/Symbol l} = 0.02)'
set ylabel 'mean |{/Symbol D}h_{max}| / D'
plot for [e in sets] rows_model(spd, "table", 1, e, 4, "0.02") using 2:10 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e, \
     0.006 with lines dt 2 lc 'black' title '0.006 D'
set title 'Worst normal error of a contact ({/Symbol l} = 0.02)'
set ylabel 'max angle error (deg)'
plot for [e in sets] rows_model(spd, "table", 1, e, 4, "0.02") using 2:9 with linespoints lw 2 pt 7 title '{/Symbol h} = '.e
unset multiplot
