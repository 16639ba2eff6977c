#!/usr/bin/env python3
"""The dense settle runs of bench/gpu/run_device_issue9.sh settle, with the memory-bandwidth roofline.

    python3 bench/gpu/collect_settle.py DEVICE_OUT_DIR "machine words" > bench/results/gpu_settle_dense_<card>.json

Bytes a particle-step must move at the least (FP64, every array read or written once per kernel; the
pair and wall kernels' partner reads assumed cached): kick-drift reads x, v, w, F, T, x_build, 1/m,
1/I, scene (20 doubles, 1 int) and writes x, v, w, F, T, 1/|w| (16 doubles): 292 B; the pair kernel reads
x, v, w, r, m, 1/|w|, material and the list count (92 B + 8 B), the list (6 partners x 4 B), the
tangential history of its contacts (6 x 24 B, read and written: 288 B) and adds into F and T (96 B); the
wall kernel reads x, r, scene, class (40 B); the kick reads v, w, F, T, 1/m, 1/I and writes v, w (160 B).
About 1000 B in all: the bound is copy bandwidth / 1000 B particle-steps per second.
"""
import json, sys

BYTES_PER_PARTICLE_STEP = 292 + 100 + 24 + 288 + 96 + 40 + 160
d, machine = sys.argv[1], sys.argv[2]
copy = json.load(open(f"{d}/copy.json"))
bw = copy["kernel_copy_GB_per_s"] * 1e9
runs = [json.loads(l) for l in open(f"{d}/settle_dense.jsonl") if l.strip().startswith("{")]
for r in runs:
    r["roofline_particle_steps_per_s"] = bw / BYTES_PER_PARTICLE_STEP
    r["fraction_of_roofline"] = r["particle_steps_per_s_last_quarter"] / r["roofline_particle_steps_per_s"]
print(json.dumps({"machine": machine, "gpu": open(f"{d}/gpu.txt").read().strip(), "backend": "CUDA (Kokkos 3.4.01, sm_90), FP64",
                  "command": "build-cuda/bench/bench_settle N STEPS dense; build-cuda/bench/bench_copy_bandwidth 4096",
                  "bytes_per_particle_step_model": BYTES_PER_PARTICLE_STEP, "copy_bandwidth": copy,
                  "target_particle_steps_per_s_at_N_ge_4M": 2e9, "runs": runs}, indent=2))
