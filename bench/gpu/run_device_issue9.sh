#!/usr/bin/env bash
# What the issue-9 device calls run (from the repository root on the GPU machine, with build-cuda/cli,
# build-cuda/tests, build-cuda/bench and build-cuda/libs carried there; scripts/device/pack.sh --backend cuda):
#   bench/gpu/run_device_issue9.sh tests    every CUDA test executable, in turn (RUN_TESTS_FILTER: a gtest filter)
#   bench/gpu/run_device_issue9.sh settle   the dense settle scene at N = 10k .. 8M and the copy bandwidth
#   bench/gpu/run_device_issue9.sh batch "1 8 64" [t1 t2]   batched percolation cases per hour
#   bench/gpu/run_device_issue9.sh profile "1 8 64" [duration]  time by phase of short batched percolation runs
#   bench/gpu/run_device_issue9.sh ncu [N]  (NCU_SETTLE_ARGS: more bench_settle options) Nsight Compute's speed-of-light and memory sections of the force
#                                           and kick-drift kernels in the dense settle scene (N spheres, 1M)
#   bench/gpu/run_device_issue9.sh ncu-batch [M]   the same for a batch of M percolation scenes (64)
#   bench/gpu/run_device_issue9.sh asfor [M] [t1] [t2]        reductions as parallel_reduce against parallel_for
#                                           (SimOptions::reductions_as_for) in one call: dense settle and a batch
#   bench/gpu/run_device_issue9.sh sweep SWEEP.toml [batch] [limit]   a chunk of a dataset sweep (issue 8),
#                                           batched (SIZE_SPREAD: --batch-size-spread, 1.3; SWEEP_SECONDS: 480),
#                                           its folder (snapshots and checkpoints left out) comes back
#                                           as a tarball. To go on on a new machine, unpack it under runs/, delete
#                                           the batch_checkpoint.json of unfinished cases, and carry runs/NAME
# Results go to $OUT (or ./device-out).
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
mkdir -p "$OUT"
[ -e /work/main ] || { mkdir -p /work && ln -s "$PWD" /work/main; }  # generated test sources hold absolute paths
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1
# Nsight Compute on the GPU machine (the ncu modes): on PATH or in CUDA's usual folders
find_ncu() { command -v ncu || ls /usr/local/cuda/bin/ncu /usr/local/cuda/nsight-compute*/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1; }
case "${1:?tests|settle|batch}" in
  tests)
    # every test executable of the CUDA build, one after another. Side by side they are slower, not faster:
    # processes on one GPU time-slice it, and on an H200 (2026-12-21) ten at once made each test 4-5x
    # slower (the DEM suite alone takes 100 s). Each executable's log and gtest XML, and rc.txt, go to $OUT.
    for exe in build-cuda/tests/sievelab_dem_tests build-cuda/tests/run/sievelab_run_tests \
               $(find build-cuda/tests -mindepth 2 -maxdepth 2 -type f -perm -u+x \( -name 'sievelab_*_tests' -o -name 'test_*' \) \
                 ! -name sievelab_run_tests | sort); do
      name=$(basename "$exe")
      timeout "${TEST_TIMEOUT:-400}" "$exe" --gtest_filter="${RUN_TESTS_FILTER:-*}" --gtest_output="xml:$OUT/$name.xml" \
        > "$OUT/$name.txt" 2>&1
      echo "$name rc $?" >> "$OUT/rc.txt"
    done ;;
  settle)
    build-cuda/bench/bench_copy_bandwidth 4096 > "$OUT/copy.json" 2>&1
    for spec in "10000 4000" "100000 2000" "1000000 600" "4000000 300" "8000000 200"; do
      set -- $spec
      build-cuda/bench/bench_settle "$1" "$2" dense >> "$OUT/settle_dense.jsonl" 2>> "$OUT/settle_err.txt"
    done ;;
  asfor)
    # the step's monitors as parallel_reduce (asfor=0: at most 256 blocks in Kokkos 3.4's CUDA reductions)
    # against parallel_for with threshold atomics (asfor=1, SimOptions::reductions_as_for, the GPU default
    # since 2026-12-22), side by side in one call: the dense settle, then a batch of M thesis percolation beds
    build-cuda/bench/bench_copy_bandwidth 4096 > "$OUT/copy_bandwidth.json" 2>> "$OUT/asfor_err.txt"
    for spec in "100000 2000" "1000000 600" "4000000 300" "8000000 200"; do
      set -- $spec
      for mode in 0 1 0 1; do
        build-cuda/bench/bench_settle "$1" "$2" dense "asfor=$mode" >> "$OUT/settle_asfor.jsonl" 2>> "$OUT/asfor_err.txt"
      done
    done
    M=${2:-64}
    for mode in false true; do
      BATCH_ARGS="--set scene.reductions_as_for=$mode" bench/batch/bench_percolation_batch.sh build-cuda/cli/sievelab \
        "$M" "${3:-0.7}" "${4:-0.9}" "$PWD/batch-asfor-$mode" 2>> "$OUT/asfor_err.txt"
      cp "$PWD/batch-asfor-$mode/times.txt" "$OUT/batch_times_asfor_$mode.txt"
      tar czf "$OUT/batch_asfor_$mode.tgz" "batch-asfor-$mode"
    done ;;
  batch)
    for M in ${2:-1 8 64}; do  # one archive per batch size, so that a call cut short keeps what it finished
      bench/batch/bench_percolation_batch.sh build-cuda/cli/sievelab "$M" "${3:-0.7}" "${4:-0.9}" "$PWD/batch-out" \
        2>> "$OUT/batch_err.txt"
      tar czf "$OUT/batch_M$M.tgz" batch-out
    done ;;
  profile)
    dur=${3:-0.05}
    for M in ${2:-1 8 64}; do
      seq 1 "$M" | sed 's/^/scene.seed=/' > "$OUT/cases_$M.txt"
      build-cuda/cli/sievelab batch scenarios/percolation/vibrated_base.toml --cases "$OUT/cases_$M.txt" \
        --out "$PWD/profile-out/M$M" --set scene.duration="$dur" --set insert.fines.time="$(awk "BEGIN{print 0.8*$dur}")" \
        --profile > "$OUT/profile_M$M.txt" 2>&1
      echo "M $M rc $?" >> "$OUT/rc.txt"
      grep -h '"neighbor_rebuilds"\|"particle_steps_per_s"' "$PWD/profile-out/M$M/case_0000/summary.json" >> "$OUT/profile_M$M.txt"
    done ;;
  ncu)
    NCU=$(find_ncu)
    if [ -z "$NCU" ]; then echo "no ncu on this machine" > "$OUT/ncu.txt"; exit 0; fi
    # the kernels by their functor types (Kokkos labels are not visible to ncu without a tools library);
    # skip the first steps' launches (allocation, the first rebuild)
    "$NCU" --kernel-name-base demangled --kernel-name 'regex:PairForceKernel|WallForceKernel|KickDriftKernel|KickDriftAsFor' \
      --launch-skip 30 --launch-count 3 --section SpeedOfLight --section MemoryWorkloadAnalysis --section Occupancy \
      --section LaunchStats build-cuda/bench/bench_settle "${2:-1000000}" 40 dense ${NCU_SETTLE_ARGS:-} > "$OUT/ncu.txt" 2>&1
    echo "ncu rc $?" >> "$OUT/rc.txt" ;;
  ncu-batch)
    # the same sections for the kernels of a batch of M thesis-size percolation scenes (default 64) in the
    # pour, where the batch runs at ~60 % of the dense settle's rate per particle (docs/batching.md)
    NCU=$(find_ncu)
    if [ -z "$NCU" ]; then echo "no ncu on this machine" > "$OUT/ncu_batch.txt"; exit 0; fi
    M=${2:-64}
    seq 1 "$M" | sed 's/^/scene.seed=/' > "$OUT/cases_ncu_$M.txt"
    "$NCU" --kernel-name-base demangled --kernel-name 'regex:PairForceKernel|WallForceKernel|KickDriftKernel|KickDriftAsFor' \
      --launch-skip 3000 --launch-count 6 --section SpeedOfLight --section MemoryWorkloadAnalysis --section Occupancy \
      --section LaunchStats build-cuda/cli/sievelab batch scenarios/percolation/vibrated_base.toml \
      --cases "$OUT/cases_ncu_$M.txt" --out "$PWD/ncu-batch-out" --set scene.duration=0.05 --set insert.fines.time=0.04 --set output.snapshots=false \
      > "$OUT/ncu_batch.txt" 2>&1
    echo "ncu-batch rc $?" >> "$OUT/rc.txt" ;;
  sweep)
    sweep=${2:?sweep file}
    dir=$PWD/runs/$(basename "$sweep" .toml)
    # stopped (Ctrl-C: the running batch checkpoints, the finished ones are kept) in time for the tarball
    timeout -s INT -k 30 "${SWEEP_SECONDS:-480}" build-cuda/cli/sievelab sweep "$sweep" --out "$dir" --batch "${3:-64}" \
      --batch-size-spread "${SIZE_SPREAD:-1.3}" --limit "${4:-64}" > "$OUT/sweep_log.txt" 2>&1
    echo "sweep rc $?" >> "$OUT/rc.txt"
    # the tables only: snapshots (first and last frame of every case) and the checkpoint of a batch that was
    # stopped are too big to carry back (16 MiB a file); they stay on the machine, which resumes from them
    # while it is warm
    tar czf "$OUT/$(basename "$sweep" .toml)_chunk.tgz" --exclude=snapshots --exclude=checkpoint.svl \
      -C "$(dirname "$dir")" "$(basename "$dir")" ;;
esac
