#!/bin/sh
# Reproduces bench/results/superellipse_*: the superellipse benchmarks, then the charts.
# Usage: bench/superellipse/run_all.sh BUILD_DIR   (BUILD_DIR holds bench/superellipse/superellipse_*)
# The packing results (superellipse_packing*, _coordination_mu, _contact_count_bias, _phi_lambda) come from
# run_packing_grid.sh runs collected with collect_packing.py / collect_lambda.py and contact_count_bias.
set -eu
build=${1:?usage: run_all.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
results="$here/../results"
bin="$build/bench/superellipse"
cd "$results"
"$bin/superellipse_solver_robustness" superellipse_solver_robustness 50000 2000 > /dev/null
"$bin/superellipse_speed_accuracy" superellipse_speed_accuracy 4000 > /dev/null
"$bin/superellipse_table_accuracy" superellipse_table_accuracy 1000 > /dev/null
"$bin/superellipse_packing_speed" superellipse_packing_speed 0.4 > /dev/null
gnuplot "$here/plot_superellipse.gp"
gnuplot "$here/plot_packing_speed.gp"
