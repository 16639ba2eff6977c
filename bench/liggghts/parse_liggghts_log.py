#!/usr/bin/python3
"""Turn one settle.in run (LIGGGHTS log + per-rank RSS files) into the benchmark JSON.

Usage:
  parse_liggghts_log.py --log LOG --rss RSS_FILE [RSS_FILE ...] --n N --ranks R --steps S
                        [--baseline-log LOG --baseline-rss F [F ...] --baseline-n NB]
                        [--command CMD] [--out FILE]

Prints one JSON object (and writes it to --out via a temporary file + rename).
RSS files hold GNU time's "%M %U %S" (maximum resident set size in KiB, user and
system CPU seconds) of one rank each.
Standard library only.
"""
import argparse
import json
import math
import os
import re
import sys

DIAMETER = 0.002
DENSITY = 2500.0
GRAVITY = 9.81
MASS = DENSITY * math.pi * DIAMETER ** 3 / 6.0
# "settled": total kinetic energy (translation + rotation) at or below 1e-3 of its
# peak over the thermo samples, from that sample to the end of the run.
SETTLED_KE_FRACTION_OF_PEAK = 1e-3
# scale for reporting the final kinetic energy: m g d, the energy of a one-diameter drop
ENERGY_SCALE = MASS * GRAVITY * DIAMETER


def fail(msg):
    sys.exit(f"parse_liggghts_log: {msg}")


def read_text(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")


def rss_and_cpu(paths):
    """Sum over ranks of GNU time's "%M %U %S": (max RSS in MiB, user+system CPU s or None)."""
    total_kb = 0
    cpu = 0.0
    for p in paths:
        txt = read_text(p).strip().splitlines()
        fields = txt[-1].split() if txt else []
        try:
            total_kb += int(fields[0])
            cpu = None if cpu is None or len(fields) < 3 else cpu + float(fields[1]) + float(fields[2])
        except (IndexError, ValueError):
            fail(f"{p}: expected GNU time '%M %U %S' output (KiB, s, s), got {txt!r}")
    return total_kb / 1024.0, cpu


def parse_log(path, steps):
    """Return version, warnings, memory, loop time, thermo rows of the timed run, final row."""
    text = read_text(path)
    m = re.search(r"^LIGGGHTS \((Version [^)]*)\)", text, re.M)
    version = m.group(1) if m else None
    warnings = sorted(set(l.strip() for l in text.splitlines() if "WARNING" in l))
    mem = [float(x) for x in re.findall(r"Memory usage per processor = ([0-9.eE+-]+) Mbytes", text)]
    loops = re.findall(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", text, re.M)
    timed = [(float(t), int(p)) for t, p, s in loops if int(s) == steps]
    if not timed or not mem:
        fail(f"{path}: no 'Loop time ... for {steps} steps' / 'Memory usage' line; did the run finish?")
    # thermo blocks: header line starting with "Step", rows until "Loop time"
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].split()[:1] == ["Step"]:
            cols = lines[i].split()
            rows = []
            i += 1
            while i < len(lines) and not lines[i].startswith("Loop time"):
                vals = lines[i].split()
                if len(vals) == len(cols):
                    try:
                        rows.append(dict(zip(cols, map(float, vals))))
                    except ValueError:
                        pass
                i += 1
            blocks.append(rows)
        i += 1
    if len(blocks) < 2:
        fail(f"{path}: expected the timed run's thermo block and the final 'run 0' block")
    return version, warnings, mem, timed[0][0], blocks[0], blocks[-1][-1]


def settled_step(rows):
    """First thermo step from which KE stays <= SETTLED_KE_FRACTION_OF_PEAK * peak KE."""
    peak = max(r["KinEng"] + r["rke"] for r in rows)
    step = None
    for r in rows:
        ke = r["KinEng"] + r["rke"]
        if peak > 0 and ke <= SETTLED_KE_FRACTION_OF_PEAK * peak:
            if step is None:
                step = int(r["Step"])
        else:
            step = None
    return step


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--log", required=True)
    ap.add_argument("--rss", nargs="+", required=True)
    ap.add_argument("--n", type=int, required=True)
    ap.add_argument("--ranks", type=int, required=True)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--baseline-log")
    ap.add_argument("--baseline-rss", nargs="+")
    ap.add_argument("--baseline-n", type=int)
    ap.add_argument("--command", default="")
    ap.add_argument("--loadavg-start", default="")
    ap.add_argument("--out")
    a = ap.parse_args()

    version, warnings, mem_mb, loop_s, thermo, final = parse_log(a.log, a.steps)
    rss_mb, cpu_s = rss_and_cpu(a.rss)
    res = {
        "code": "LIGGGHTS 3.8 (Debian)",
        "n": a.n,
        "ranks": a.ranks,
        "steps": a.steps,
        "loop_time_s": loop_s,
        "particle_steps_per_s": a.n * a.steps / loop_s,
        "memory_mb_per_rank_reported": mem_mb[0],
        "memory_mb_per_rank_reported_after_run": mem_mb[-1],
        "max_rss_mb_total": round(rss_mb, 2),
        "cpu_time_s_total": cpu_s,
        "bytes_per_particle": None,
        "final_max_z_mm": round(final["zmax"] * 1e3, 4),
        "contacts_per_particle": round(final["cpp"], 4),
        "machine": machine(),
        "liggghts_version": version,
        "settled_step": settled_step(thermo),
        "settled_criterion": "KE_trans+KE_rot <= 1e-3 of its peak, from this thermo step to the end",
        "final_ke_per_particle_over_mgd": (thermo[-1]["KinEng"] + thermo[-1]["rke"]) / a.n / ENERGY_SCALE,
        "thermo": [[int(r["Step"]), r["KinEng"], r["rke"], round(r["zmax"] * 1e3, 4)] for r in thermo],
        "thermo_columns": ["step", "ke_trans_J", "ke_rot_J", "max_z_mm"],
        "warnings": warnings,
        "command": a.command,
        "loadavg_at_start": a.loadavg_start,
    }
    if a.baseline_log and a.baseline_rss and a.baseline_n:
        base_mb = rss_and_cpu(a.baseline_rss)[0]
        res["baseline_n"] = a.baseline_n
        res["baseline_max_rss_mb_total"] = round(base_mb, 2)
        res["bytes_per_particle"] = round((rss_mb - base_mb) * 1024 * 1024 / (a.n - a.baseline_n), 1)
        res["bytes_per_particle_note"] = (
            "(sum of per-rank max RSS at n) - (same at baseline_n, same ranks and steps), "
            "divided by (n - baseline_n); the baseline removes the fixed cost of the binary, "
            "shared libraries and MPI buffers. Includes the neighbour bins of the taller box.")
    text = json.dumps(res, indent=1)
    if a.out:
        tmp = a.out + ".tmp"
        with open(tmp, "w") as f:
            f.write(text + "\n")
        os.replace(tmp, a.out)
    print(text)


if __name__ == "__main__":
    main()
