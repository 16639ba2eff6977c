#!/usr/bin/env bash
# One device call of 2026-12-22 (issue 9), most important first: reduce against for side by side
# (run_device_issue9.sh asfor: dense settle and a batch of 64 percolation beds), the whole CUDA DEM suite
# with the reductions (the default) and again with the for launch (SIEVELAB_TEST_REDUCTIONS_AS_FOR=1), the
# batch and restart tests, ncu of the
# force and kick-drift kernels at 1M, and the superellipse packing test fixed on 2026-12-21.
# Carry build-cuda/gpu_bundle.tar.xz; results under $OUT (bench/gpu/collect_asfor.py reads them).
tar xJf build-cuda/gpu_bundle.tar.xz && export LD_LIBRARY_PATH=$PWD/build-cuda/libs
[ -e /work/main ] || { mkdir -p /work && ln -s "$PWD" /work/main; }
mkdir -p "$OUT/t"
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/t/gpu.txt"
(OUT=$OUT/a timeout 220 bash bench/gpu/run_device_issue9.sh asfor 64); echo "asfor $?" >> "$OUT/t/rc.txt"
timeout 130 build-cuda/tests/sievelab_dem_tests --gtest_output="xml:$OUT/t/dem.xml" > "$OUT/t/dem.txt" 2>&1
echo "dem $?" >> "$OUT/t/rc.txt"
SIEVELAB_TEST_REDUCTIONS_AS_FOR=1 timeout 130 build-cuda/tests/sievelab_dem_tests --gtest_output="xml:$OUT/t/dem_as_for.xml" \
  > "$OUT/t/dem_as_for.txt" 2>&1
echo "dem_as_for $?" >> "$OUT/t/rc.txt"
timeout 100 build-cuda/tests/run/sievelab_run_tests --gtest_filter='Restart.*:BatchRun.*' --gtest_output="xml:$OUT/t/run.xml" \
  > "$OUT/t/run.txt" 2>&1
echo "run $?" >> "$OUT/t/rc.txt"
(OUT=$OUT/n NCU_SETTLE_ARGS=asfor=1 timeout 60 bash bench/gpu/run_device_issue9.sh ncu 1000000); echo "ncu $?" >> "$OUT/t/rc.txt"
timeout 30 build-cuda/tests/superellipse/sievelab_superellipse_dem_tests --gtest_filter='SuperellipsePacking.*' \
  > "$OUT/t/se.txt" 2>&1
echo "se $?" >> "$OUT/t/rc.txt"
cat "$OUT/t/rc.txt"; tail -3 "$OUT/t/dem.txt"; cat "$OUT"/a/batch_times_asfor_*.txt
grep -o '"n":[0-9]*\|"particle_steps_per_s":[0-9.e+]*\|"reductions_as_for_option":-*[0-9]' "$OUT/a/settle_asfor.jsonl" | paste - - - 
