#!/usr/bin/env bash
# Mixed precision on a GPU (issue 9 §2), from the repository root on the GPU machine with
# build-cuda/tests/sievelab_dem_tests, build-cuda/bench/bench_settle and build-cuda/libs carried:
#   bench/gpu/run_device_precision.sh
# 1. accuracy: the DEM tests that check pair contacts against closed forms, FP64 and mixed
#    (bench/precision/accuracy.py), and the whole DEM suite in mixed precision;
# 2. speed: the dense settle scene at 1M and 4M spheres, FP64 and mixed alternating, twice each;
# 3. ncu: speed-of-light of the pair-force kernel at 1M, FP64 and mixed.
# Everything lands in $OUT/precision.tgz (one file) plus $OUT/precision_summary.txt.
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
D=$PWD/precision-out
mkdir -p "$OUT" "$D"
[ -e /work/main ] || { mkdir -p /work && ln -s "$PWD" /work/main; }
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$D/gpu.txt" 2>&1
start=$SECONDS
PARTS=${PRECISION_PARTS:-"accuracy settle ncu"}   # a short call: PRECISION_PARTS=settle
if [[ $PARTS == *accuracy* ]]; then
timeout 150 python3 bench/precision/accuracy.py build-cuda "$D/accuracy_cuda.json" > "$D/accuracy_log.txt" 2>&1
echo "accuracy rc $? at $((SECONDS - start)) s" >> "$D/rc.txt"
SIEVELAB_TEST_PRECISION=mixed timeout 200 build-cuda/tests/sievelab_dem_tests --gtest_brief=1 > "$D/dem_tests_mixed.txt" 2>&1
echo "dem mixed rc $? at $((SECONDS - start)) s" >> "$D/rc.txt"
fi
[[ $PARTS == *settle* ]] && for spec in "1000000 500" "4000000 200"; do
  set -- $spec
  for rep in 1 2; do
    for prec in "" mixed; do
      timeout 60 build-cuda/bench/bench_settle "$1" "$2" dense $prec >> "$D/settle_precision.jsonl" 2>> "$D/settle_err.txt"
    done
  done
done
echo "settle done at $((SECONDS - start)) s" >> "$D/rc.txt"
NCU=$(command -v ncu || ls /usr/local/cuda/bin/ncu /usr/local/cuda/nsight-compute*/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1)
if [[ $PARTS != *ncu* ]]; then
  :
elif [ -n "$NCU" ]; then
  for prec in "" mixed; do
    timeout 90 "$NCU" --kernel-name-base demangled --kernel-name 'regex:PairForceKernel' --launch-skip 30 --launch-count 1 \
      --section SpeedOfLight --section MemoryWorkloadAnalysis --section Occupancy --section ComputeWorkloadAnalysis \
      build-cuda/bench/bench_settle 1000000 40 dense $prec > "$D/ncu_pair_${prec:-fp64}.txt" 2>&1
    echo "ncu ${prec:-fp64} rc $? at $((SECONDS - start)) s" >> "$D/rc.txt"
  done
else
  echo "no ncu on this machine" >> "$D/rc.txt"
fi
tar czf "$OUT/precision.tgz" -C "$(dirname "$D")" "$(basename "$D")"
cp "$D/rc.txt" "$OUT/precision_summary.txt"
