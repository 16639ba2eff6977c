#!/usr/bin/env bash
# Sets up what the tests need (Debian packages, Kokkos Serial, the build in build/) and runs them with ctest.
#   scripts/test.sh [ctest arguments...]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$ROOT/scripts/setup.sh" --backend serial
cd "$ROOT/build"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 900 "$@"
