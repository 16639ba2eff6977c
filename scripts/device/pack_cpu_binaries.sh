#!/usr/bin/env bash
# Builds a portable CPU (Serial) `sievelab` for another machine, such as the GPU machine, whose CPU may
# differ (no -march=native) and which has none of Debian's libraries: the shared libraries the binary
# needs (HDF5, toml++, libstdc++ ...; not glibc itself) are copied next to it.
#   scripts/device/pack_cpu_binaries.sh            -> build-dev/cli/sievelab and build-dev/libs/
# Run there with:  LD_LIBRARY_PATH=$PWD/build-dev/libs build-dev/cli/sievelab run ...
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
./scripts/setup.sh --backend serial --no-build
cmake -S . -B build-dev -DKokkos_ROOT="$ROOT/.deps/kokkos-serial" -DSIEVELAB_NATIVE=OFF -DSIEVELAB_ENABLE_ML=OFF \
  -DSIEVELAB_ENABLE_SUPERELLIPSE=OFF -DSIEVELAB_BUILD_TESTS=OFF -DSIEVELAB_BUILD_BENCH=OFF >/dev/null
cmake --build build-dev --target sievelab -j "$(nproc)"
rm -rf build-dev/libs && mkdir -p build-dev/libs
# every resolved dependency except the C library and the dynamic loader, which the other machine has
ldd build-dev/cli/sievelab | awk '/=> \// {print $3}' |
  grep -Ev '/(libc|libm|libpthread|libdl|librt|ld-linux[^/]*)\.so' |
  while read -r lib; do cp -L "$lib" build-dev/libs/; done
echo "packed: build-dev/cli/sievelab with $(ls build-dev/libs | wc -l) libraries in build-dev/libs ($(du -sh build-dev/libs | cut -f1))"
