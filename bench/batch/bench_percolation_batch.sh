#!/usr/bin/env bash
# Throughput of thesis-size vibrated percolation cases batched on one device (issue 9 §3): M cases of
# scenarios/percolation/vibrated_base.toml (N_D = 5000 + N0 = 500, d/D = 0.17, 4 s each in the thesis),
# their amplitude and frequency spread over A/D = 0.05-0.30 and f = 5-25 Hz (moderate cases: one case
# that blows up would stop its whole batch), run as one `sievelab batch` to t2; its progress lines give the
# wall time at t1 (to about a second). As in bench/percolation/bench_vibrated_bed.sh the difference is the
# cost of (t2 - t1) simulated seconds of the vibrated beds; bench/batch/collect.py projects a 4 s case:
#     cases per hour = M x 3600 / (W(t1) + (4 - t1) (W(t2) - W(t1)) / (t2 - t1)).
# Needs only bash and awk (the GPU machine has no Python):
#   bench/batch/bench_percolation_batch.sh SIEVELAB_BINARY "M1 M2 ..." t1 t2 OUTDIR
#   python3 bench/batch/collect.py OUTDIR > result.json
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${1:?sievelab binary}
MS=${2:-"1 8 64 256"}
T1=${3:-0.7}
T2=${4:-0.9}
DEST=${5:-batch-out}
SCENE=${SCENE:-$ROOT/scenarios/percolation/vibrated_base.toml}  # another scene for a quick check of the script
mkdir -p "$DEST"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for M in $MS; do
  # M cases on a stratified grid over the ranges (deterministic): A/D = 0.05 + 0.25 u_k, f = 5 + 20 v_k
  awk -v m="$M" 'BEGIN { D = 0.0117; for (k = 0; k < m; k++) { u = (k + 0.5) / m; v = (k * 0.6180339887498949) % 1.0;
      printf "walls.floor.vibration.amplitude=%.6g walls.floor.vibration.frequency=%.6g scene.seed=%d\n",
             (0.05 + 0.25 * u) * D, 5 + 20 * v, k + 1 } }' > "$DEST/cases_$M.txt"
  T=$T2
  log="$DEST/log_${M}_$T.txt"
  start=$(date +%s.%N)
  "$BIN" batch "$SCENE" --cases "$DEST/cases_$M.txt" --out "$TMP/b_${M}_$T" \
    --set scene.duration=$T --set output.snapshots=false ${BATCH_ARGS:-} 2> "$log" || { tail "$log" >&2; exit 1; }
  end=$(date +%s.%N)
  # elapsed (time loop only) at the first progress line at or past t1, and at the last; the set-up before
  # the loop is the rest of the command's wall time
  e1=$(awk -v t1="$T1" '/^  t = / && $3 + 0 >= t1 { for (i = 1; i <= NF; i++) if ($i == "elapsed") { print $(i + 1); exit } }' "$log")
  e2=$(awk '/^  t = / { for (i = 1; i <= NF; i++) if ($i == "elapsed") e = $(i + 1) } END { print e }' "$log")
  awk -v m="$M" -v t1="$T1" -v t2="$T" -v s="$start" -v e="$end" -v e1="$e1" -v e2="$e2" \
    'BEGIN { printf "%s %s %.3f %.3f\n%s %s %.3f %.3f\n", m, t1, 0, (e - s) - e2 + e1, m, t2, 0, e - s }' >> "$DEST/times.txt"
  mkdir -p "$DEST/summaries_${M}_$T"
  for c in "$TMP/b_${M}_$T"/case_*; do cp "$c/summary.json" "$DEST/summaries_${M}_$T/$(basename "$c").json"; done
done
