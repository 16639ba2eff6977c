#!/usr/bin/env bash
# Builds the GPU peer of issue 9: LAMMPS (Debian bookworm's `lammps` source, 20220106) with its KOKKOS and
# GRANULAR packages against the project's own Kokkos 3.4.01 CUDA install (scripts/setup.sh --backend cuda
# --no-build makes .deps/kokkos-cuda, with the CUDA-13 and sm_90 patches). Nothing of LAMMPS is kept in the
# repository: the source comes from Debian, the build goes to ${LAMMPS_DIR:-/work/lammps-src}.
#
#   bench/lammps/build_lammps_kokkos.sh          -> $LAMMPS_DIR/lammps-*/build-kk/lmp
#
# Two changes to the source, both local to the build:
#  - src/KOKKOS/npair_kokkos.cpp sizes the shared memory of NPairKokkosBuildFunctorSize (the neighbour
#    build of finite-size particles) for 5 doubles per atom where the kernel stores 6 (x, y, z, type,
#    radius, and the id): 5 -> 6 (found by the issue's author; without it the build kernel overruns).
#  - the KOKKOS styles that a granular run does not use are left out (moved aside), so that nvcc compiles
#    24 KOKKOS files instead of 127 (on the 2-core development machine the build took 45 min at nice 19 with the
#    cores mostly free, 2 h when they were shared with other runs).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DIR=${LAMMPS_DIR:-/work/lammps-src}
KOKKOS=${KOKKOS_ROOT:-$ROOT/.deps/kokkos-cuda}
[ -d "$KOKKOS" ] || { echo "no Kokkos CUDA install at $KOKKOS: run scripts/setup.sh --backend cuda --no-build" >&2; exit 1; }
mkdir -p "$DIR" && cd "$DIR"
ls lammps_*.orig.tar.xz >/dev/null 2>&1 || apt-get source --download-only lammps
SRC=$(ls -d lammps-*/ 2>/dev/null | head -1 || true)
if [ -z "$SRC" ]; then
  tar xJf lammps_*.orig.tar.xz --wildcards '*/cmake/*' '*/src/*'
  SRC=$(ls -d lammps-*/ | head -1)
fi
cd "$SRC"
# the KOKKOS styles a granular run needs (verlet_kokkos: the KOKKOS package refuses any other run style)
keep=" kokkos atom_kokkos atom_map_kokkos atom_vec_kokkos comm_kokkos comm_tiled_kokkos min_kokkos
  min_linesearch_kokkos neighbor_kokkos neigh_list_kokkos neigh_bond_kokkos fix_nh_kokkos nbin_kokkos npair_kokkos
  npair_halffull_kokkos domain_kokkos modify_kokkos fix_minimize_kokkos atom_vec_sphere_kokkos atom_vec_atomic_kokkos
  verlet_kokkos pair_gran_hooke_history_kokkos fix_nve_sphere_kokkos fix_neigh_history_kokkos "
kept() { echo "$keep" | tr -s ' \n' '\n' | grep -qx "$1"; }
if [ ! -d pruned ]; then
  mkdir pruned
  for f in src/KOKKOS/*.cpp; do
    b=$(basename "$f" .cpp)
    kept "$b" && continue
    mv "$f" pruned/
    [ -e "src/KOKKOS/$b.h" ] && mv "src/KOKKOS/$b.h" pruned/
  done
  sed -i 's/NPairKokkosBuildFunctorSize<\(.*\)> f(data,atoms_per_bin \* 5 \*/NPairKokkosBuildFunctorSize<\1> f(data,atoms_per_bin * 6 */' \
    src/KOKKOS/npair_kokkos.cpp
  [ "$(grep -c 'BuildFunctorSize<.*atoms_per_bin \* 6 \*' src/KOKKOS/npair_kokkos.cpp)" -eq 2 ] ||
    { echo "the npair_kokkos.cpp fix did not apply" >&2; exit 1; }
fi
# a tree pruned with an older keep list gets back what the list now keeps
for f in pruned/*.cpp; do
  [ -e "$f" ] || continue
  b=$(basename "$f" .cpp)
  if kept "$b"; then mv "$f" src/KOKKOS/; [ -e "pruned/$b.h" ] && mv "pruned/$b.h" src/KOKKOS/; fi
done
export PATH=/usr/local/cuda/bin:$PATH
cmake -S cmake -B build-kk -DCMAKE_BUILD_TYPE=Release -DPKG_KOKKOS=ON -DPKG_GRANULAR=ON -DEXTERNAL_KOKKOS=ON \
  -DKokkos_ROOT="$KOKKOS" -DCMAKE_CXX_COMPILER="$ROOT/.deps/kokkos-3.4.01-src/bin/nvcc_wrapper" -DBUILD_MPI=OFF \
  -DBUILD_OMP=OFF -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF -DWITH_GZIP=OFF -DBUILD_TOOLS=OFF \
  -DBUILD_SHARED_LIBS=OFF >/dev/null
cmake --build build-kk -j "$(nproc)"
echo "built $DIR/${SRC}build-kk/lmp"
