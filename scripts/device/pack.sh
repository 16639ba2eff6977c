#!/usr/bin/env bash
# Builds sievelab for another machine, such as the GPU machine, which has none of Debian's libraries and
# whose CPU may differ, and copies next to the binaries every shared library they need (HDF5, toml++,
# libstdc++, the CUDA runtime ...; not glibc, and not the GPU driver, which that machine has):
#   scripts/device/pack.sh                 Serial, portable (no -march=native): build-dev/cli/sievelab
#   scripts/device/pack.sh --backend cuda  CUDA (sm_90): build-cuda/cli/sievelab and the test executables
# The libraries go to <build>/libs. Run there with, for example:
#   LD_LIBRARY_PATH=$PWD/build-cuda/libs build-cuda/tests/sievelab_dem_tests
#   SIEVELAB_BIN=build-cuda/cli/sievelab scripts/device/run_jobs.sh bench/percolation/jobs_device.txt 4
# and carry <build>/cli/sievelab, <build>/tests (CUDA) and <build>/libs to the machine.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
BACKEND=serial
[ "${1:-}" = "--backend" ] && BACKEND=${2:?--backend serial|cuda}
case "$BACKEND" in
  serial)
    ./scripts/setup.sh --backend serial --no-build
    BDIR=build-dev
    cmake -S . -B "$BDIR" -DKokkos_ROOT="$ROOT/.deps/kokkos-serial" -DSIEVELAB_NATIVE=OFF -DSIEVELAB_ENABLE_ML=OFF \
      -DSIEVELAB_ENABLE_SUPERELLIPSE=OFF -DSIEVELAB_ENABLE_OSMESA=OFF -DSIEVELAB_ENABLE_OPENVDB=OFF \
      -DSIEVELAB_ENABLE_MPI=OFF -DSIEVELAB_BUILD_TESTS=OFF -DSIEVELAB_BUILD_BENCH=OFF >/dev/null
    cmake --build "$BDIR" --target sievelab -j "$(nproc)"
    EXES=("$BDIR/cli/sievelab") ;;
  cuda)
    ./scripts/setup.sh --backend cuda   # builds build-cuda/ (sm_90, host code generic)
    BDIR=build-cuda
    mapfile -t EXES < <(find "$BDIR/cli" "$BDIR/tests" -maxdepth 2 -type f -perm -u+x -name 'sievelab*') ;;
  *) echo "unknown backend $BACKEND (serial or cuda)" >&2; exit 2 ;;
esac
rm -rf "$BDIR/libs" && mkdir -p "$BDIR/libs"
# every resolved dependency except the C library, the dynamic loader and the GPU driver
for exe in "${EXES[@]}"; do ldd "$exe"; done | awk '/=> \// {print $3}' | sort -u |
  grep -Ev '/(libc|libm|libpthread|libdl|librt|libresolv|libcuda|ld-linux[^/]*)\.so' |
  while read -r lib; do cp -L "$lib" "$BDIR/libs/"; done
echo "packed ${#EXES[@]} executables of $BDIR with $(ls "$BDIR/libs" | wc -l) libraries in $BDIR/libs ($(du -sh "$BDIR/libs" | cut -f1))"
