#!/usr/bin/env python3
"""Collects the summary.json files of run_packing_grid.sh into one results file (bench/results/).

  collect_packing.py GRID_DIR OUT.json [--note TEXT] [--command TEXT] [--commit HASH]

--command: the command line that ran the grid (recorded as is); --commit: the commit the sievelab binary was built
at (default: this checkout's HEAD).

Rows per run; per-mu mean coordination numbers; phi against alpha per (eta, mu); the table-vs-exact whole-packing
speed-up for every case run with both models (same machine, same scene, CPU time of the simulation phase)."""
import glob
import json
import os
import subprocess
import sys
from datetime import datetime, timezone
from collections import defaultdict


def lscpu():
    info = {}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            k, _, v = line.partition(":")
            if k.strip() in ("Model name", "CPU(s)", "Architecture"):
                info[k.strip()] = v.strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return info


def option(name, default=""):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def head_commit():
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True,
                              cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def main():
    grid, out = sys.argv[1], sys.argv[2]
    note = option("--note")
    command = option("--command")
    commit = option("--commit") or head_commit()
    rows = []
    for path in sorted(glob.glob(os.path.join(grid, "*", "summary.json"))):
        with open(path) as f:
            s = json.load(f)
        sp = s["species"][0]
        rows.append({
            "run": os.path.basename(os.path.dirname(path)),
            "model": s["model"], "eta": sp["eta"], "alpha": sp["alpha"], "mu": s["parameters"]["mu"],
            "seed": s["seed"], "circularity": sp["circularity"], "particles": s["particles"],
            "packing_fraction": s["packing_fraction"], "coordination_number": s["coordination_number"],
            "coordination_number_exact_geometry": s.get("coordination_number_exact_geometry"),
            "rattler_fraction": s["rattler_fraction"], "bed_height_D": s["bed_height_D"],
            "band_D": s["band_D"], "settled": s["settled"], "final_max_speed": s["final_max_speed"],
            "simulated_time_s": s["simulated_time_s"], "steps": s["steps"],
            "solver_failures": s["solver_failures"], "max_overlap_over_D": s["max_overlap_over_D"],
            "pair_models": s["pair_models"], "warnings": s["warnings"],
            "simulation_wall_s": s["wall_time_s"]["simulation"],
            "simulation_cpu_s": s["cpu_time_s"]["simulation"],
            "table_build_wall_s": s["wall_time_s"]["tables"],
            "parameters": s["parameters"],
        })
    table = [r for r in rows if r["model"] == "table"]
    # The grid scene's bed height (the most common target); speed-up runs use a lower bed and are left out.
    heights = [r["parameters"]["target_height_D"] for r in table]
    grid_height = max(set(heights), key=heights.count) if heights else None
    # One row per grid case: where a case ran twice (max_time 1.5 s and 0.8 s), keep the 0.8 s run, which the
    # rest of the grid used.
    best = {}
    for r in table:
        if r["parameters"]["target_height_D"] != grid_height:
            continue
        k = (r["eta"], r["alpha"], r["mu"], r["seed"])
        if k not in best or r["parameters"]["max_time"] < best[k]["parameters"]["max_time"]:
            best[k] = r
    table = list(best.values())
    cn_by_mu = defaultdict(list)
    for r in table:
        cn_by_mu[r["mu"]].append(r["coordination_number"])
    phi_curves = defaultdict(dict)
    for r in table:
        phi_curves[f"eta={r['eta']:g}, mu={r['mu']:g}"][f"{r['alpha']:g}"] = round(r["packing_fraction"], 4)
    speedups = []
    # Pairs of runs of the same case and scene settings (bed height, max_time) with both models.
    def case(r):
        return (r["eta"], r["alpha"], r["mu"], r["seed"], r["parameters"]["target_height_D"],
                r["parameters"]["max_time"])
    exact_runs = {case(r): r for r in rows if r["model"] == "exact"}
    for r in rows:
        if r["model"] != "table" or case(r) not in exact_runs:
            continue
        e = exact_runs[case(r)]
        # Per simulated step, so that runs stopping at different times compare.
        t_cpu = r["simulation_cpu_s"] / r["steps"]
        e_cpu = e["simulation_cpu_s"] / e["steps"]
        speedups.append({
            "table_run": r["run"], "exact_run": e["run"],
            "eta": r["eta"], "alpha": r["alpha"], "mu": r["mu"], "seed": r["seed"], "particles": r["particles"],
            "target_height_D": r["parameters"]["target_height_D"], "max_time_s": r["parameters"]["max_time"],
            "steps": {"table": r["steps"], "exact": e["steps"]},
            "table_cpu_ms_per_step": 1e3 * t_cpu, "exact_cpu_ms_per_step": 1e3 * e_cpu,
            "speedup_cpu_per_step": e_cpu / t_cpu,
            "speedup_wall_per_step": (e["simulation_wall_s"] / e["steps"]) / (r["simulation_wall_s"] / r["steps"]),
            "packing_fraction": {"table": r["packing_fraction"], "exact": e["packing_fraction"]},
            "coordination_number": {"table": r["coordination_number"], "exact": e["coordination_number"],
                                    "table_bed_counted_exactly": r["coordination_number_exact_geometry"]},
        })
    result = {
        "benchmark": "superellipse packing (thesis 7.2.4, Table 7-3; issue 5 section 3)",
        "note": note,
        "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "commit": commit,
        "command": command,
        "machine": {"lscpu": lscpu(), "shared": "2 CPUs shared with other engineers' jobs",
                    "build": "Release, Kokkos Serial backend, one process (nice -n 10)"},
        "runs": len(rows),
        "mean_coordination_number_by_mu": {f"{mu:g}": sum(v) / len(v) for mu, v in sorted(cn_by_mu.items())},
        "packing_fraction_vs_alpha": dict(sorted(phi_curves.items())),
        "table_vs_exact_whole_packing": speedups,
        "rows": rows,
    }
    with open(out, "w") as f:
        json.dump(result, f, indent=1, sort_keys=False)
        f.write("\n")
    # The grid as CSV for plot_packing.gp: table runs of the grid scene only (no speed-up or check runs).
    csv_path = os.path.splitext(out)[0] + ".csv"
    with open(csv_path, "w") as f:
        f.write("eta,alpha,mu,circularity,particles,packing_fraction,coordination_number,"
                "coordination_number_exact_geometry,settled,simulated_time_s\n")
        for r in sorted(table, key=lambda r: (r["eta"], r["mu"], r["alpha"])):
            if r["parameters"]["target_height_D"] != grid_height:
                continue
            cne = r["coordination_number_exact_geometry"]
            f.write(f"{r['eta']},{r['alpha']},{r['mu']},{r['circularity']:.6f},{r['particles']},"
                    f"{r['packing_fraction']:.6f},{r['coordination_number']:.6f},"
                    f"{'' if cne is None else f'{cne:.6f}'},{int(r['settled'])},{r['simulated_time_s']:.3f}\n")


if __name__ == "__main__":
    main()
