#!/usr/bin/env bash
# Does the vibrated bed of Table 3-2 resonate inside the thesis's frequency range (1-35 Hz)?
# Runs the bed of scenarios/percolation/vibrated_base.toml without fines (its one "fine" is made a bed-size
# sphere, so the time step is the bed's) at a fixed peak acceleration, over frequencies and two Young's
# moduli (1e7 Pa as used, 1e9 Pa = Table 3-2's "1e7 kg/(cm s^2)" read literally), then
# bench/percolation/bed_resonance.py measures how the bed follows its floor.
#
#   bench/percolation/bed_resonance.sh OUTDIR [GAMMA] [JOBS]       (needs a built ./build/cli/sievelab)
#   E_LIST="1e8" bench/percolation/bed_resonance.sh OUTDIR ...      other moduli (Pa)
set -euo pipefail
out=${1:?usage: bed_resonance.sh OUTDIR [GAMMA] [JOBS]}
gamma=${2:-0.3}
jobs=${3:-2}
bin=${SIEVELAB:-./build/cli/sievelab}
mkdir -p "$out"
cases=()
for E in ${E_LIST:-1e7 1e9}; do
  for f in 2 5 10 15 20 25 30 35; do cases+=("$E $f"); done
done
run_case() {
  local E=$1 f=$2
  local A
  A=$(/usr/bin/python3 -c "import math; print($gamma*9.81/(2*math.pi*$f)**2)")
  local dir="$out/E${E}_f${f}"
  [ -f "$dir/summary.json" ] && return 0
  "$bin" run scenarios/percolation/vibrated_base.toml --set scene.duration=1.5 \
    --set materials.glass.youngs_modulus="$E" --set classes.fines.diameter=0.0117 --set classes.fines.count=1 \
    --set walls.floor.vibration.frequency="$f" --set walls.floor.vibration.amplitude="$A" \
    --set output.snapshot_interval=0.0025 --set output.observer_interval=0.001 --out "$dir" --quiet
}
export -f run_case; export out gamma bin
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -L 1 bash -c 'run_case $0 $1'
