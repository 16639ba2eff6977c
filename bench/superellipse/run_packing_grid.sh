#!/bin/bash
# Runs packings of the Table 7-3 grid one after the other (one process, nice -n 10: the machine is shared) and
# collects their summary.json files with collect_packing.py.
#   run_packing_grid.sh SIEVELAB SCENE OUTDIR CASES
# CASES: a file of lines "eta alpha mu model [seed [extra pack options...]]" (model: table or exact), e.g.
# "2.0 1.5 0.3 exact 1 --max-time 0.5". A case whose summary.json exists is skipped, so the script can be stopped
# and started again.
set -euo pipefail
sievelab=$1 scene=$2 out=$3 cases=$4
mkdir -p "$out"
while read -r eta alpha mu model seed extra; do
  [[ -z "$eta" || "$eta" == \#* ]] && continue
  seed=${seed:-1}
  suffix=$(echo "${extra:-}" | tr -c 'A-Za-z0-9.\n' '_' | sed 's/^_*//')
  dir="$out/${model}_eta${eta}_alpha${alpha}_mu${mu}_seed${seed}${suffix:+_$suffix}"
  [[ -f "$dir/summary.json" ]] && continue
  echo "$(date -u +%H:%M:%S) $dir" >&2
  nice -n 10 "$sievelab" superellipse pack "$scene" --out "$dir" --tables "$out/tables" \
    --eta "$eta" --alpha "$alpha" --mu "$mu" --model "$model" --seed "$seed" ${extra:-} > "$dir.log" 2>&1 \
    || echo "failed: $dir (see $dir.log)" >&2
done < "$cases"
