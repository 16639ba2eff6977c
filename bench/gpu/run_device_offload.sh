#!/usr/bin/env bash
# The first GPU run of the OpenMPTarget (OpenMP offload, clang 14) build, with the CUDA build beside it
# (docs/openmp-offload.md §5). From the repository root on the GPU machine, with the folder that
# scripts/bundle-offload-runtime.sh wrote (default build-omptarget/travel, holding offload-runtime.tar.xz) carried:
#   bench/gpu/run_device_offload.sh [TRAVEL_DIR]
# 1. records nvidia-smi and the machine (gpu.txt)
# 2. unpacks the runtime into /tmp, links its lib/libcuda.so to the driver's libcuda.so.1, sets
#    LD_LIBRARY_PATH and OMP_TARGET_OFFLOAD=MANDATORY (a run that cannot offload fails instead of falling back)
# 3. offload_probe (the CUDA plugin alone: does it load, how many devices does it see), then a smoke run
#    (bench_settle 1000 20 dense, LIBOMPTARGET_INFO=16: every kernel launch with its grid); if the offload
#    runtime does not come up, the same again with LIBOMPTARGET_INFO=-1 LIBOMPTARGET_DEBUG=1 LD_DEBUG=libs
#    into logs.txt, and the OpenMPTarget runs below are skipped
# 4. sievelab_dem_tests (OpenMPTarget): gtest XML and log
# 5. bench_settle N STEPS dense at N = 100000 (2000 steps) and 1000000 (600 steps), OpenMPTarget
# 6. the same two bench_settle runs with the CUDA build, if the bundle holds bin/cuda/bench_settle or
#    build-cuda/bench/bench_settle was carried (then with build-cuda/libs or build-cuda/gpu-libs)
# Every step has a timeout, and all of them together stay within OFFLOAD_BUDGET_S (default 380 s).
# $OUT gets 6 files: gpu.txt, summary.json, omptarget_dem_tests.xml, omptarget_dem_tests.log, settle.jsonl
# (one bench_settle JSON object a line; "backend" says OpenMPTarget or Cuda), logs.txt (everything else).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$ROOT"
TRAVEL=${1:-${OFFLOAD_TRAVEL:-build-omptarget/travel}}
OUT=${OUT:-$ROOT/device-out}
BUDGET=${OFFLOAD_BUDGET_S:-380}
TESTS_TIMEOUT=${OFFLOAD_TESTS_TIMEOUT:-140}
SETTLE_SPECS=${OFFLOAD_SETTLE_SPECS:-"100000:2000:45 1000000:600:75"}   # N:STEPS:timeout (OpenMPTarget)
CUDA_TIMEOUT=${OFFLOAD_CUDA_TIMEOUT:-20}
SETTLE_ARGS=${OFFLOAD_SETTLE_ARGS:-dense}   # bench_settle's options after N STEPS (e.g. "dense mixed")
# for a dry run of this script without a GPU: OFFLOAD_POLICY=DISABLED (host fallback), OFFLOAD_GTEST_FILTER
POLICY=${OFFLOAD_POLICY:-MANDATORY}
GTEST_FILTER=${OFFLOAD_GTEST_FILTER:-*}
mkdir -p "$OUT"
RTROOT=${OFFLOAD_RTROOT:-/tmp/sievelab-offload}
rm -rf "$RTROOT"
mkdir -p "$RTROOT/steps"
LOGS="$OUT/logs.txt"
: > "$LOGS"
: > "$OUT/settle.jsonl"
START=$SECONDS
note() { printf '[%4ds] %s\n' $((SECONDS - START)) "$*" | tee -a "$LOGS"; }
[ -e /work/main ] || { mkdir -p /work && ln -s "$ROOT" /work/main; } 2>/dev/null  # as run_device_issue9.sh

# run_step NAME TIMEOUT STDOUT_FILE ENV_ASSIGNMENTS... -- COMMAND...
# Runs COMMAND under `timeout`, capped by what is left of the budget; stderr goes to logs.txt (at most 2 MB a
# step), stdout to STDOUT_FILE. Writes steps/NAME.meta (rc, wall, timed_out, limit) for summary.json.
run_step() {
  local name=$1 limit=$2 outfile=$3
  shift 3
  local envs=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  local left=$((BUDGET - (SECONDS - START) - 10))
  if [ $left -lt 5 ]; then
    note "$name: skipped, no time left in the ${BUDGET} s budget"
    printf 'rc=skipped\nwall=0\ntimed_out=0\nlimit=0\ncmd=%s\n' "$*" > "$RTROOT/steps/$name.meta"
    return 0
  fi
  [ "$limit" -gt "$left" ] && limit=$left
  note "$name: $* (timeout ${limit} s)"
  local t0 t1 rc
  t0=$(date +%s.%N)
  env "${envs[@]}" timeout -k 5 "$limit" "$@" > "$outfile" 2> "$RTROOT/steps/$name.err"
  rc=$?
  t1=$(date +%s.%N)
  {
    echo "----- $name stderr (first 2 MB)"
    head -c 2000000 "$RTROOT/steps/$name.err"
  } >> "$LOGS"
  local to=0
  [ $rc -eq 124 ] || [ $rc -eq 137 ] && to=1
  printf 'rc=%s\nwall=%s\ntimed_out=%s\nlimit=%s\ncmd=%s\nenv=%s\n' "$rc" "$(awk "BEGIN{print $t1-$t0}")" "$to" "$limit" \
    "$*" "${envs[*]}" > "$RTROOT/steps/$name.meta"
  note "$name: rc $rc, $(awk "BEGIN{printf \"%.1f\", $t1-$t0}") s$([ $to -eq 1 ] && echo ', TIMED OUT')"
  return $rc
}

# -------------------------------------------------------------- 1. the machine
{
  echo "gpu: $(nvidia-smi --query-gpu=name,driver_version,memory.total,compute_cap,clocks.max.sm --format=csv,noheader 2>&1 | head -4 | tr '\n' ';')"
  date -u
  uname -a
  nvidia-smi 2>&1
  echo "glibc: $(ldd --version 2>&1 | head -1)"
  echo "libcuda: $(ldconfig -p 2>/dev/null | grep -E 'libcuda\.so' | tr '\n' ' ')"
  echo "nproc: $(nproc)"
} > "$OUT/gpu.txt" 2>&1

# -------------------------------------------------------------- 2. the runtime
OMPT_OK=1
RT="$RTROOT/offload-runtime"
TARBALL="$TRAVEL/offload-runtime.tar.xz"
unpack() {  # tar's -J needs the xz program; Python's tarfile (lzma) does without it
  tar -C "$RTROOT" -xJf "$TARBALL" 2>> "$LOGS" ||
    python3 -c 'import sys, tarfile; tarfile.open(sys.argv[1]).extractall(sys.argv[2])' "$TARBALL" "$RTROOT" 2>> "$LOGS"
}
if [ -f "$TARBALL" ] && unpack; then
  note "unpacked $TARBALL ($(stat -c %s "$TARBALL") bytes) into $RTROOT"
  cat "$RT/MANIFEST.txt" >> "$LOGS" 2>/dev/null
else
  note "no usable $TARBALL: the OpenMPTarget runs are skipped"
  OMPT_OK=0
fi
LIBCUDA=""
for c in $(ldconfig -p 2>/dev/null | awk '/libcuda\.so\.1 / {print $NF}') /usr/local/nvidia/lib64/libcuda.so.1 \
         /usr/local/nvidia/lib/libcuda.so.1 /usr/lib/x86_64-linux-gnu/libcuda.so.1 /usr/lib64/libcuda.so.1; do
  case "$c" in *stubs*|*compat*) continue ;; esac
  [ -e "$c" ] && { LIBCUDA=$c; break; }
done
if [ -n "$LIBCUDA" ]; then
  note "driver library: $LIBCUDA"
  [ -d "$RT/lib" ] && ln -sf "$LIBCUDA" "$RT/lib/libcuda.so"
else
  note "no libcuda.so.1 found (ldconfig -p, /usr/local/nvidia, /usr/lib*): the CUDA plugin will find no device"
fi
OMPT_BIN="$RT/bin/omptarget"
[ -x "$OMPT_BIN/sievelab_dem_tests" ] || OMPT_BIN=""
if [ $OMPT_OK -eq 1 ] && [ -z "$OMPT_BIN" ]; then note "the bundle holds no bin/omptarget"; OMPT_OK=0; fi
OMPT_ENV=(LD_LIBRARY_PATH="$RT/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" OMP_TARGET_OFFLOAD="$POLICY")
# the CUDA comparison: from the bundle, else a carried build-cuda
CUDA_BENCH="" CUDA_LIBS=""
if [ -x "$RT/bin/cuda/bench_settle" ]; then
  CUDA_BENCH="$RT/bin/cuda/bench_settle"; CUDA_LIBS="$RT/lib"
elif [ -x build-cuda/bench/bench_settle ]; then
  CUDA_BENCH="$ROOT/build-cuda/bench/bench_settle"
  CUDA_LIBS="$ROOT/build-cuda/libs:$ROOT/build-cuda/gpu-libs${RT:+:$RT/lib}"
fi
{
  echo "----- ldd on this machine"
  for b in ${OMPT_BIN:+"$OMPT_BIN"/*}; do echo "$b:"; env "${OMPT_ENV[@]}" ldd "$b" 2>&1; done
  [ -d "$RT/lib" ] && { echo "libomptarget.rtl.cuda.so:"; env "${OMPT_ENV[@]}" ldd "$RT/lib/libomptarget.rtl.cuda.so" 2>&1; }
  [ -n "$CUDA_BENCH" ] && { echo "$CUDA_BENCH:"; LD_LIBRARY_PATH="$CUDA_LIBS" ldd "$CUDA_BENCH" 2>&1; }
} >> "$LOGS"

# -------------------------------------------------------------- 3. smoke: does the offload runtime come up?
if [ $OMPT_OK -eq 1 ] && [ -x "$RT/bin/offload_probe" ]; then
  # the CUDA plugin alone, as libomptarget loads it: dlopen error, or the number of devices it sees
  run_step offload_probe 20 "$RTROOT/probe.out" "${OMPT_ENV[@]}" -- "$RT/bin/offload_probe"
  note "offload_probe (CUDA plugin): $(tr '\n' ' ' < "$RTROOT/probe.out")"
fi
if [ $OMPT_OK -eq 1 ]; then
  run_step omptarget_smoke 30 "$RTROOT/smoke.out" "${OMPT_ENV[@]}" LIBOMPTARGET_INFO=16 -- \
    "$OMPT_BIN/bench_settle" 1000 20 dense
  rc=$?
  if [ $rc -eq 0 ] && grep -q '"backend"' "$RTROOT/smoke.out"; then
    note "offload smoke run: $(head -c 400 "$RTROOT/smoke.out")"
    note "kernel launches reported by LIBOMPTARGET_INFO: $(grep -c -i 'launching kernel' "$RTROOT/steps/omptarget_smoke.err")"
  else
    note "offload smoke run FAILED (rc $rc): again with LIBOMPTARGET_INFO=-1 LIBOMPTARGET_DEBUG=1 LD_DEBUG=libs" \
      "(which libraries and plugins load); OpenMPTarget runs skipped"
    run_step omptarget_smoke_debug 25 "$RTROOT/smoke_debug.out" "${OMPT_ENV[@]}" LIBOMPTARGET_INFO=-1 \
      LIBOMPTARGET_DEBUG=1 LD_DEBUG=libs -- "$OMPT_BIN/bench_settle" 1000 2 dense
    cat "$RTROOT/smoke.out" "$RTROOT/smoke_debug.out" >> "$LOGS" 2>/dev/null
    OMPT_OK=0
  fi
fi

# -------------------------------------------------------------- 4. the DEM test suite
if [ $OMPT_OK -eq 1 ]; then
  run_step omptarget_dem_tests "$TESTS_TIMEOUT" "$OUT/omptarget_dem_tests.log" "${OMPT_ENV[@]}" -- \
    "$OMPT_BIN/sievelab_dem_tests" --gtest_output="xml:$OUT/omptarget_dem_tests.xml" --gtest_filter="$GTEST_FILTER"
  note "dem tests: $(grep -E '^\[  (PASSED|FAILED|SKIPPED) ' "$OUT/omptarget_dem_tests.log" | tr '\n' ' ')"
  grep -q '^\[  PASSED\|^\[  FAILED' "$OUT/omptarget_dem_tests.log" ||
    note "dem tests: no final line; last test started: $(grep '^\[ RUN' "$OUT/omptarget_dem_tests.log" | tail -1)"
fi

# -------------------------------------------------------------- 5./6. settle benchmarks
settle() {  # settle NAME TIMEOUT BIN LIBS N STEPS [ENV...]
  local name=$1 limit=$2 bin=$3 libs=$4 n=$5 steps=$6
  shift 6
  # shellcheck disable=SC2086  # SETTLE_ARGS: several words
  run_step "$name" "$limit" "$RTROOT/$name.json" LD_LIBRARY_PATH="$libs" "$@" -- "$bin" "$n" "$steps" $SETTLE_ARGS
  grep '^{' "$RTROOT/$name.json" >> "$OUT/settle.jsonl"
}
if [ $OMPT_OK -eq 1 ]; then
  for spec in $SETTLE_SPECS; do
    IFS=: read -r n steps limit <<< "$spec"
    settle "omptarget_settle_$n" "$limit" "$OMPT_BIN/bench_settle" "${OMPT_ENV[0]#LD_LIBRARY_PATH=}" "$n" "$steps" \
      OMP_TARGET_OFFLOAD="$POLICY"
  done
fi
if [ -n "$CUDA_BENCH" ]; then
  for spec in $SETTLE_SPECS; do
    IFS=: read -r n steps _ <<< "$spec"
    settle "cuda_settle_$n" "$CUDA_TIMEOUT" "$CUDA_BENCH" "$CUDA_LIBS" "$n" "$steps"
  done
else
  note "no CUDA bench_settle (bundle bin/cuda or build-cuda/bench): no CUDA comparison"
fi

# -------------------------------------------------------------- summary
note "done in $((SECONDS - START)) s"
python3 - "$RTROOT" "$OUT" "$TARBALL" "$LIBCUDA" <<'EOF' 2>> "$LOGS" || note "summary.json: python3 failed"
import glob, json, os, sys
rt, out, tarball, libcuda = sys.argv[1:5]
steps = []
for meta in sorted(glob.glob(os.path.join(rt, 'steps', '*.meta')), key=os.path.getmtime):
    d = dict(line.rstrip('\n').split('=', 1) for line in open(meta) if '=' in line)
    name = os.path.basename(meta)[:-5]
    step = {'name': name, 'rc': d.get('rc'), 'wall_s': float(d.get('wall', 0) or 0),
            'timed_out': d.get('timed_out') == '1', 'timeout_s': int(d.get('limit', 0) or 0),
            'command': d.get('cmd'), 'env': d.get('env', '')}
    res = os.path.join(rt, name + '.json')
    if os.path.exists(res):
        for line in open(res):
            if line.startswith('{'):
                try:
                    step['result'] = json.loads(line)
                except ValueError:
                    pass
    steps.append(step)
summary = {'what': 'OpenMPTarget (clang 14, Kokkos 3.4.01) first GPU run, CUDA beside it',
           'gpu': open(os.path.join(out, 'gpu.txt')).readline().strip()[5:],
           'bundle': tarball, 'libcuda': libcuda, 'steps': steps}
xml = os.path.join(out, 'omptarget_dem_tests.xml')
if os.path.exists(xml):
    import xml.etree.ElementTree as ET
    r = ET.parse(xml).getroot()
    summary['dem_tests'] = {k: r.get(k) for k in ('tests', 'failures', 'disabled', 'errors', 'time')}
    summary['dem_tests']['failed'] = [tc.get('classname') + '.' + tc.get('name') for tc in r.iter('testcase')
                                      if tc.find('failure') is not None]
    summary['dem_tests']['skipped'] = [tc.get('classname') + '.' + tc.get('name') for tc in r.iter('testcase')
                                       if tc.find('skipped') is not None]
cmp = {}
for s in steps:
    r = s.get('result')
    if r and 'settle' in s['name']:
        cmp.setdefault(str(r['n']), {})[r['backend']] = r['particle_steps_per_s']
summary['particle_steps_per_s'] = cmp
json.dump(summary, open(os.path.join(out, 'summary.json'), 'w'), indent=1)
EOF
ls -la "$OUT" | tee -a "$LOGS"
