#!/usr/bin/env bash
# Launch bounds on the pair-force kernel (issue 9 §2, SimOptions::pair_min_blocks): the dense settle scene at
# 1M and 4M spheres, FP64 and mixed, with no bound and with minblocks=2 and 4, alternating in one call; then
# ncu of the pair kernel at 1M with minblocks=2 (registers, occupancy). From the repository root on the GPU
# machine with build-cuda/bench/bench_settle and build-cuda/libs carried. Results: $OUT/launch_bounds.jsonl,
# $OUT/ncu_pair_minblocks*.txt.
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
mkdir -p "$OUT"
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1
for spec in "1000000 400" "4000000 150"; do
  set -- $spec
  for prec in "" mixed; do
    for mb in "" minblocks=2 minblocks=4; do
      timeout 60 build-cuda/bench/bench_settle "$1" "$2" dense $prec $mb >> "$OUT/launch_bounds.jsonl" 2>> "$OUT/launch_bounds_err.txt"
    done
  done
done
NCU=$(command -v ncu || ls /usr/local/cuda/bin/ncu /usr/local/cuda/nsight-compute*/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1)
[ -n "$NCU" ] && for mb in minblocks=2 minblocks=4; do
  timeout 60 "$NCU" --kernel-name-base demangled --kernel-name 'regex:PairForceKernel' --launch-skip 30 --launch-count 1 \
    --section SpeedOfLight --section Occupancy --section LaunchStats \
    build-cuda/bench/bench_settle 1000000 40 dense $mb > "$OUT/ncu_pair_$mb.txt" 2>&1
done
echo done >> "$OUT/launch_bounds_err.txt"
