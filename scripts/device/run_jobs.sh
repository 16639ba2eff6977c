#!/usr/bin/env bash
# Runs a list of sievelab jobs in parallel on a many-core machine (the GPU machine's 16 cores), one
# Serial process per job, at most $JOBS at once; each job is one line of JOBFILE:
#   <run-dir-name> <scene.toml> [--set key=value ...]
# Results go to runs/<run-dir-name>/; a job whose summary.json exists is skipped, one with a checkpoint
# is resumed, so the script can be called again after an interruption.
#   scripts/device/run_jobs.sh JOBFILE [JOBS]
set -uo pipefail
JOBFILE=$1
JOBS=${2:-$(nproc)}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=$(realpath "${SIEVELAB_BIN:-$ROOT/build-dev/cli/sievelab}")  # SIEVELAB_BIN=build/cli/sievelab here
LIBS=$(dirname "$(dirname "$BIN")")/libs   # scripts/device/pack.sh puts the libraries beside the build
[ -d "$LIBS" ] && export LD_LIBRARY_PATH="$LIBS${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
mkdir -p "$ROOT/runs"
run_one() {
  local name=$1 scene=$2
  shift 2
  local dir="$ROOT/runs/$name" resume=()
  [ -f "$dir/summary.json" ] && return 0
  [ -f "$dir/checkpoint.svl" ] && resume=(--resume)
  "$BIN" run "$ROOT/$scene" --out "$dir" --quiet "$@" "${resume[@]}" --set output.checkpoint_interval=120 \
    >"$ROOT/runs/$name.log" 2>&1 && echo "done: $name" || echo "FAILED: $name (see runs/$name.log)"
}
export -f run_one
export ROOT BIN
grep -v '^\s*#' "$JOBFILE" | grep -v '^\s*$' | xargs -P "$JOBS" -L 1 bash -c 'run_one "$@"' _
