#!/bin/sh
# Reproduces bench/results/superellipse_*: the three superellipse benchmarks, then the charts.
# Usage: bench/superellipse/run_all.sh BUILD_DIR   (BUILD_DIR holds bench/superellipse/superellipse_*)
set -eu
build=${1:?usage: run_all.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
results="$here/../results"
bin="$build/bench/superellipse"
cd "$results"
"$bin/superellipse_solver_robustness" superellipse_solver_robustness 50000 2000 > /dev/null
"$bin/superellipse_speed_accuracy" superellipse_speed_accuracy 4000 > /dev/null
"$bin/superellipse_table_accuracy" superellipse_table_accuracy 1000 > /dev/null
gnuplot "$here/plot_superellipse.gp"
