#!/bin/bash
# run_liggghts.sh -- time LIGGGHTS 3.8 (Debian) on the sievelab benchmark scene "settle"
# (bench/liggghts/settle.in) and print ONE JSON object on stdout.
#
# Usage: run_liggghts.sh [-n N] [-s STEPS] [-r RANKS] [-t THERMO] [-b BASELINE_N]
#                        [-w WORKDIR] [-o OUT.json] [-- extra liggghts args, e.g. -var e_in 0.467]
#   -n N           spheres (default 10000)
#   -s STEPS       time steps (default 30000)
#   -r RANKS       MPI ranks, 1 or 2 (default 1); OMP_NUM_THREADS=1
#   -t THERMO      thermo interval (default 5000)
#   -b BASELINE_N  spheres in the memory-baseline run (default 256; 0 = no baseline)
#   -w WORKDIR     where logs go (default: a new mktemp -d directory, kept)
#   -o OUT.json    also write the JSON there (temporary file + rename)
#
# Timing: LIGGGHTS's own "Loop time of T on R procs for S steps" of the timed run
# (setup, lattice creation and the final statistics are outside it).
# Memory: LIGGGHTS's "Memory usage per processor" of the timed run, and GNU time's
# maximum resident set size of each rank (each rank runs under /usr/bin/time), summed
# over ranks. GNU time's user + system CPU seconds of the ranks are reported too
# (whole process, setup included): on a loaded machine they vary less than wall time. bytes_per_particle = (RSS_total(N) - RSS_total(BASELINE_N)) /
# (N - BASELINE_N), with the baseline run on the same rank count and steps.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
n=10000; steps=30000; ranks=1; thermo=5000; base_n=256; work=""; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    -n) n="$2"; shift 2 ;;
    -s) steps="$2"; shift 2 ;;
    -r) ranks="$2"; shift 2 ;;
    -t) thermo="$2"; shift 2 ;;
    -b) base_n="$2"; shift 2 ;;
    -w) work="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "run_liggghts.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
extra=("$@")
for v in n steps ranks thermo base_n; do
  if ! [[ "${!v}" =~ ^[0-9]+$ ]]; then
    echo "run_liggghts.sh: -${v:0:1} expects a non-negative integer, got '${!v}'" >&2; exit 2
  fi
done
if [ "$ranks" -lt 1 ]; then echo "run_liggghts.sh: -r must be >= 1" >&2; exit 2; fi
if [ "$base_n" -ge "$n" ]; then echo "run_liggghts.sh: -b ($base_n) must be < -n ($n)" >&2; exit 2; fi
for exe in liggghts mpirun /usr/bin/time /usr/bin/python3; do
  command -v "$exe" >/dev/null || { echo "run_liggghts.sh: '$exe' not found (apt-get install liggghts openmpi-bin time)" >&2; exit 2; }
done

[ -n "$work" ] || work="$(mktemp -d /tmp/liggghts-settle.XXXXXX)"
mkdir -p "$work"
export OMP_NUM_THREADS=1

# run_case TAG N: one LIGGGHTS run in $work/TAG, each rank under GNU time
run_case() {
  local tag="$1" nn="$2" dir="$work/$1"
  rm -rf "$dir"; mkdir -p "$dir"
  ( cd "$dir" && mpirun --allow-run-as-root --oversubscribe -np "$ranks" \
      sh -c 'exec /usr/bin/time -f "%M %U %S" -o "rss.${OMPI_COMM_WORLD_RANK}" "$@"' sh \
      liggghts -in "$here/settle.in" -log log.liggghts -screen none -nocite \
        -var N "$nn" -var steps "$steps" -var thermo "$thermo" "${extra[@]}" ) \
    || { echo "run_liggghts.sh: LIGGGHTS failed for $tag (N=$nn); see $dir/log.liggghts" >&2; exit 1; }
}

loadavg="$(cut -d' ' -f1-3 /proc/loadavg)"
cmd="bench/liggghts/run_liggghts.sh -n $n -s $steps -r $ranks -t $thermo -b $base_n${extra:+ -- ${extra[*]}}"
echo "run_liggghts.sh: N=$n steps=$steps ranks=$ranks, logs in $work (load $loadavg)" >&2
run_case main "$n"
base_args=()
if [ "$base_n" -gt 0 ]; then
  run_case baseline "$base_n"
  base_args=(--baseline-log "$work/baseline/log.liggghts" --baseline-rss "$work"/baseline/rss.* --baseline-n "$base_n")
fi
/usr/bin/python3 "$here/parse_liggghts_log.py" --log "$work/main/log.liggghts" --rss "$work"/main/rss.* \
  --n "$n" --ranks "$ranks" --steps "$steps" "${base_args[@]}" \
  --command "$cmd" --loadavg-start "$loadavg" ${out:+--out "$out"}
