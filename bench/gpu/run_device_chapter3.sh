#!/usr/bin/env bash
# The chapter-3 runs that the CPU here cannot finish (issue 3), batched on one GPU, each batch its own
# process so that the launch-bound small batches share the card; each stops (Ctrl-C, nothing kept) at its
# own time limit so that the finished ones come back. From the repository root on the GPU machine, with
# build-cuda/cli/sievelab and build-cuda/libs carried (bench/gpu/run_device_issue9.sh says how):
#   bench/gpu/run_device_chapter3.sh [seconds]         (default 450)
# Runs (bench/percolation/cases/*.cases, overrides of the base scenes):
#   Bridgwater S1, S2, S5 x 3 seeds (8 s), S3 x 3, S4 x 3: Vp of Table 3-3's spontaneous percolation;
#   Figure 3-10's d/D = 0.085 series at f = 10 Hz, A = 0.01, 0.1, 0.3 D (4 s).
# Results: $OUT/chapter3_runs.tgz (summary.json, observers and passes of every case; snapshots left out).
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
LIMIT=${1:-450}
mkdir -p "$OUT" runs/chapter3
[ -e /work/main ] || { mkdir -p /work && ln -s "$PWD" /work/main; }
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
BIN=build-cuda/cli/sievelab
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1
run_batch() {  # name base-scene cases-file
  local name=$1 base=$2 cases=$3
  ( start=$(date +%s)
    timeout -s INT -k 20 "$LIMIT" "$BIN" batch "$base" --cases "$cases" --out "runs/chapter3/$name" \
      --set output.snapshot_interval=0 > "runs/chapter3/$name.log" 2>&1
    echo "$name rc $? wall $(( $(date +%s) - start )) s" >> "$OUT/rc.txt" ) &
}
run_batch bridgwater_S1_S2_S5 scenarios/percolation/bridgwater_base.toml bench/percolation/cases/bridgwater_S1_S2_S5.cases
run_batch bridgwater_S3 scenarios/percolation/bridgwater_base.toml bench/percolation/cases/bridgwater_S3.cases
run_batch bridgwater_S4 scenarios/percolation/bridgwater_base.toml bench/percolation/cases/bridgwater_S4.cases
run_batch fig3_10_d0.085 scenarios/percolation/vibrated_base.toml bench/percolation/cases/fig3_10_d0.085.cases
wait
find runs/chapter3 -name snapshots -type d -prune -exec rm -rf {} +
tar czf "$OUT/chapter3_runs.tgz" runs/chapter3
