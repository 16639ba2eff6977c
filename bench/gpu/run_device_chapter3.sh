#!/usr/bin/env bash
# The chapter-3 runs that the CPU here cannot finish (issue 3), batched on one GPU. From the repository root
# on the GPU machine, with build-cuda/cli/sievelab and build-cuda/libs carried (bench/gpu/run_device_issue9.sh
# says how):
#   bench/gpu/run_device_chapter3.sh BATCH [seconds]     (default 480 s)
# BATCH is one of the case lists in bench/percolation/cases/ (overrides of the base scenes):
#   bridgwater_S1_S2_S5  Bridgwater S1, S2, S5 x 3 seeds (8 s, dt 4.8e-6 s: 1.7e6 steps)
#   bridgwater_S3        S3 x 3 (dt 2.7e-6 s: 3.0e6 steps)       bridgwater_S4   S4 x 3 (dt 1.8e-6 s: 4.4e6 steps)
#   fig3_10_d0.085       Figure 3-10's d/D = 0.085 series at f = 10 Hz, A = 0.01, 0.1, 0.3 D (4 s, 1.1e6 steps)
#   threshold_static_full  the static full-size bed at d/D = 0.10, 0.13, 0.17, 0.20 x 2 seeds (4 s)
# These batches are small (3-9 scenes of 4 000-5 500 particles): a step is launch-bound, so their cost is the
# step count. Measured (2026-12-13, H200): four such batches sharing the card as four processes ran at
# 690-710 steps/s each, time-sliced; so they run here one at a time. A batch stops (SIGINT) at the time limit
# with its checkpoint, and the next call continues it: carry runs/chapter3/BATCH back (the tarball of $OUT,
# split into parts under the 16 MiB a file may have), untar it, and run the same command.
# Results: $OUT/chapter3_BATCH.tgz.partNN (the run directories, checkpoint included while unfinished).
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
NAME=${1:?batch name (bench/percolation/cases/NAME.cases)}
LIMIT=${2:-480}
mkdir -p "$OUT" runs/chapter3
[ -e /work/main ] || { mkdir -p /work && ln -s "$PWD" /work/main; }
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
BIN=build-cuda/cli/sievelab
case $NAME in fig3_10*|threshold_*) base=scenarios/percolation/vibrated_base.toml ;; *) base=scenarios/percolation/bridgwater_base.toml ;; esac
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1
resume=()
[ -e "runs/chapter3/$NAME/case_0000/checkpoint.svl" ] && resume=(--resume)
start=$(date +%s)
timeout -s INT -k 60 "$LIMIT" "$BIN" batch "$base" --cases "bench/percolation/cases/$NAME.cases" --out "runs/chapter3/$NAME" \
  --set output.snapshot_interval=0 "${resume[@]}" >> "runs/chapter3/$NAME.log" 2>&1
echo "$NAME rc $? wall $(( $(date +%s) - start )) s ${resume[*]}" >> "$OUT/rc.txt"
find runs/chapter3 -name snapshots -type d -prune -exec rm -rf {} +
tar czf - -C runs/chapter3 "$NAME" "$NAME.log" | split -b 15m -d - "$OUT/chapter3_$NAME.tgz.part"
