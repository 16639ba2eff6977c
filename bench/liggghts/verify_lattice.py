#!/usr/bin/python3
"""Check the initial lattice that settle.in builds against the scene "settle" spec.

Usage: verify_lattice.py N lattice_check.dump [JITTER_MM]
(the dump is written by `liggghts -in settle.in -var N <N> -var verify 1
[-var jitter_mm <JITTER_MM>]`).

The spec (issue 2): spacing s = 2.5 mm, 16 x 16 sites per layer at
x = (i+0.5)s, y = (j+0.5)s, layer k at z = 1.25 mm + k s, filled layer by layer,
row by row (i fastest) until N spheres; d = 2 mm, rho = 2500 kg/m^3.
With JITTER_MM = A > 0, site idx = i + 16 j + 256 k is moved by
dx = A (2 frac(idx a1) - 1), dy = A (2 frac(idx a2) - 1), a1, a2 of the R2 sequence
(settle.in's optional deterministic offsets, recomputed here independently).
Exits 0 when the dump holds exactly the first N sites (to 1e-12 m) and every
sphere has the expected radius and mass, otherwise prints what differs and exits 1.
Standard library only.
"""
import math
import sys

SPACING = 0.0025
SITES_PER_ROW = 16
DIAMETER = 0.002
DENSITY = 2500.0
TOL_POS = 1e-12  # metres; lattice arithmetic in double is exact to ~1e-18 m here
R2_A1 = 0.7548776662466927  # 1/g, 1/g^2 for g the root of x^3 = x + 1 (R2 sequence)
R2_A2 = 0.5698402909980532


def frac(v):
    return v - math.floor(v)


def spec_sites(n, jitter_m=0.0):
    """First n lattice sites in fill order: i fastest, then j, then layer k."""
    sites = []
    for idx in range(n):
        i = idx % SITES_PER_ROW
        j = (idx // SITES_PER_ROW) % SITES_PER_ROW
        k = idx // (SITES_PER_ROW * SITES_PER_ROW)
        dx = jitter_m * (2 * frac(idx * R2_A1) - 1)
        dy = jitter_m * (2 * frac(idx * R2_A2) - 1)
        sites.append(((i + 0.5) * SPACING + dx, (j + 0.5) * SPACING + dy, 0.00125 + k * SPACING))
    return sites


def read_dump(path):
    """Return list of dicts from a LAMMPS/LIGGGHTS custom dump (one snapshot)."""
    with open(path) as f:
        lines = f.read().splitlines()
    try:
        head = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    except StopIteration:
        sys.exit(f"verify_lattice: {path}: no 'ITEM: ATOMS' line; not a custom dump")
    cols = lines[head].split()[2:]
    rows = []
    for lineno, line in enumerate(lines[head + 1:], start=head + 2):
        vals = line.split()
        if len(vals) != len(cols):
            sys.exit(f"verify_lattice: {path}:{lineno}: expected {len(cols)} columns "
                     f"({' '.join(cols)}), got {len(vals)}")
        rows.append(dict(zip(cols, map(float, vals))))
    return rows


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    n = int(sys.argv[1])
    jitter_m = float(sys.argv[3]) * 1e-3 if len(sys.argv) == 4 else 0.0
    rows = read_dump(sys.argv[2])
    problems = []
    if len(rows) != n:
        problems.append(f"dump has {len(rows)} spheres, expected N = {n}")
    want = sorted(spec_sites(n, jitter_m))
    got = sorted((r["x"], r["y"], r["z"]) for r in rows)
    worst = 0.0
    for w, g in zip(want, got):
        worst = max(worst, max(abs(a - b) for a, b in zip(w, g)))
    if worst > TOL_POS:
        problems.append(f"largest position difference {worst:.3e} m > {TOL_POS:g} m")
    mass = DENSITY * math.pi * DIAMETER ** 3 / 6.0
    for r in rows:
        if abs(r["radius"] - DIAMETER / 2) > 1e-15 or abs(r["mass"] / mass - 1) > 1e-12:
            problems.append(f"sphere id {int(r['id'])}: radius {r['radius']} mass {r['mass']}, "
                            f"expected {DIAMETER / 2} and {mass}")
            break
    if problems:
        print("verify_lattice: FAIL: " + "; ".join(problems))
        sys.exit(1)
    print(f"verify_lattice: OK: {n} spheres on the spec lattice, jitter {jitter_m * 1e3:g} mm "
          f"(max |dx| = {worst:.1e} m), "
          f"radius {DIAMETER / 2} m, mass {mass:.6e} kg")


if __name__ == "__main__":
    main()
