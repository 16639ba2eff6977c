#!/usr/bin/env bash
# The GPU peer comparison of issue 9, in one device call: LAMMPS KOKKOS gran/hooke/history/kk on the
# touching lattice (bench/lammps/touching.in) and sievelab's dense settle (bench_settle N STEPS dense, FP64)
# at N = 1e5, 1e6 and 4e6, on the same card. From the repository root on the GPU machine, with
# build-cuda/bench/bench_settle, build-cuda/libs and build-cuda/peer/lmp carried (bench/lammps/README.md:
# cp "$LAMMPS_DIR"/lammps-*/build-kk/lmp build-cuda/peer/).
#   bench/gpu/run_device_peer.sh          results in $OUT: lammps_n*_newton_{off,on}.log, settle_dense.jsonl, gpu.txt
set -uo pipefail
OUT=${OUT:-$PWD/device-out}
mkdir -p "$OUT"
export LD_LIBRARY_PATH=$PWD/build-cuda/libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1
# n^3 spheres: 46^3 = 97 336, 100^3 = 1e6, 159^3 = 4 019 679.
# newton off (KOKKOS's own default on a GPU): with newton on, sphere atoms' forces and torques on ghosts go
# back by the host-side ("classic") reverse communication every step (atom_vec_sphere_kokkos has no device
# routine for torque: comm_f_only = 0), which on 2026-12-21 left the run 15-36x below the peer figures of the issue
# (bench/results/lammps_peer_h100_2026-12-21.json). newton on is run once at the smallest size to show it.
for spec in "46 4000 off" "100 2000 off" "159 1000 off" "46 1000 on"; do
  set -- $spec
  (cd bench/lammps && timeout 100 ../../build-cuda/peer/lmp -k on g 1 -sf kk -pk kokkos neigh half newton "$3" \
     -var n "$1" -var steps "$2" -in touching.in -log none) > "$OUT/lammps_n$1_newton_$3.log" 2>&1
  echo "lammps n $1 newton $3 rc $?" >> "$OUT/rc.txt"
done
for spec in "97336 2000" "1000000 600" "4019679 300"; do
  set -- $spec
  timeout 150 build-cuda/bench/bench_settle "$1" "$2" dense >> "$OUT/settle_dense.jsonl" 2>> "$OUT/settle_err.txt"
  echo "settle $1 rc $?" >> "$OUT/rc.txt"
done
