#!/usr/bin/env bash
# Copies what a dataset keeps of a sweep folder into data/: the manifest (sweep.json), the table
# (results.csv), the failures (failed.json) and, per finished or failed case, its summary.json,
# sweep_case.json, error.json, case_failed.json (the sweep's record of a failure, which --collect-only
# reads) and pass records (percolation_passes.csv). Snapshots, checkpoints, logs and
# time series stay behind. The copy is itself a sweep folder: `sievelab sweep --collect-only DST` rebuilds
# its table, and a sweep run on a copy of it (cp -r DST runs/NAME; sievelab sweep FILE --out runs/NAME)
# runs only the cases still missing.
#   bench/percolation/export_sweep.sh runs/percolation_table3_2 data/percolation_table3_2
set -euo pipefail
SRC=${1:?sweep folder}
DST=${2:?destination}
[ -f "$SRC/sweep.json" ] || { echo "$SRC has no sweep.json: not a sweep folder" >&2; exit 2; }
mkdir -p "$DST/cases"
cp "$SRC/sweep.json" "$SRC/results.csv" "$DST/"
[ -f "$SRC/failed.json" ] && cp "$SRC/failed.json" "$DST/"
n=0
for c in "$SRC"/cases/*/; do
  id=$(basename "$c")
  [ -f "$c/summary.json" ] || [ -f "$c/case_failed.json" ] || continue  # not run, or interrupted
  mkdir -p "$DST/cases/$id"
  for f in summary.json sweep_case.json error.json case_failed.json percolation_passes.csv; do
    [ -f "$c/$f" ] && cp "$c/$f" "$DST/cases/$id/"
  done
  n=$((n + 1))
done
echo "exported $n cases of $SRC to $DST"
