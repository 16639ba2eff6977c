#!/usr/bin/env python3
"""Accuracy of the mixed-precision pair forces (issue 9): runs the DEM tests that compare particle-particle
contacts with closed forms (Hertz impact, Eq. 3.3 restitution, energy conservation, the settled bed) in FP64 and
in mixed precision, and reads the numbers they print. Wall contacts are FP64 in both modes and are left out.

    bench/precision/accuracy.py BUILD_DIR [OUT.json]

The references are the tests' own (closed forms of ORACLES.md), so nothing here is computed by the engine
except the measured values."""
import json, os, re, subprocess, sys, time

FILTER = "HertzImpact.SphereSphere*:Restitution.TsujiLawMatchesOracleTable:Energy.*:SettledBed.*"


def run(binary, precision):
    env = dict(os.environ, SIEVELAB_TEST_PRECISION=precision)
    t0 = time.time()
    p = subprocess.run([binary, "--gtest_filter=" + FILTER], env=env, capture_output=True, text=True)
    wall = time.time() - t0
    out = p.stdout
    r = {"tests_passed": p.returncode == 0, "wall_s_on_this_backend": round(wall, 2), "impact": [],
         "restitution_pair": [], "energy_drift": None, "settled_bed": None}
    for m in re.finditer(r"\[ impact \] pair v0 = ([\d.]+) m/s: delta_max ([\d.e+-]+) \(ref ([\d.e+-]+)\), "
                         r"t_c ([\d.e+-]+) s \(ref ([\d.e+-]+)\)", out):
        v0, d, dref, tc, tref = map(float, m.groups())
        r["impact"].append({"v0_m_per_s": v0, "delta_max_rel_error": d / dref - 1, "t_c_rel_error": tc / tref - 1})
    for m in re.finditer(r"\[ restitution \] pair gamma_n = ([\d.]+): e ([\d.]+) \(ref ([\d.]+)\)", out):
        g, e, ref = map(float, m.groups())
        r["restitution_pair"].append({"gamma_n": g, "e": e, "e_ref": ref, "error": e - ref})
    m = re.search(r"\[ energy \] worst relative drift over 1e5 steps: ([\d.e+-]+)", out)
    if m:
        r["energy_drift"] = float(m.group(1))
    m = re.search(r"\[ settled bed \] packing fraction ([\d.]+), mean coordination ([\d.]+)", out)
    if m:
        r["settled_bed"] = {"packing_fraction": float(m.group(1)), "coordination": float(m.group(2))}
    return r


def main():
    build = sys.argv[1]
    binary = os.path.join(build, "tests", "sievelab_dem_tests")
    res = {"benchmark": "issue 9: accuracy of FP32 pair forces (scene.precision = \"mixed\") against FP64",
           "command": "bench/precision/accuracy.py " + build, "filter": FILTER,
           "fp64": run(binary, "double"), "mixed": run(binary, "mixed")}
    a, b = res["fp64"], res["mixed"]
    worst = lambda rows, k: max(abs(x[k]) for x in rows) if rows else None
    res["worst"] = {
        prec: {"impact_delta_max_rel_error": worst(r["impact"], "delta_max_rel_error"),
               "impact_t_c_rel_error": worst(r["impact"], "t_c_rel_error"),
               "restitution_abs_error": worst(r["restitution_pair"], "error"), "energy_drift": r["energy_drift"]}
        for prec, r in (("fp64", a), ("mixed", b))}
    text = json.dumps(res, indent=1)
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as f:
            f.write(text + "\n")
    print(text)
    return 0 if a["tests_passed"] and b["tests_passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
