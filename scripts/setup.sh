#!/usr/bin/env bash
# sievelab set-up: Debian packages, Kokkos 3.4.01 from Debian's trilinos source, and the project build.
#
#   scripts/setup.sh [--backend serial|openmp|cuda|openmptarget] [--build-type Release|Debug] [--no-build]
#                    [--target T ...]
#
# serial (default, CI)   build/           Kokkos Serial
# openmp                 build-openmp/    Kokkos OpenMP + Serial
# cuda                   build-cuda/      Kokkos CUDA (nvcc at /usr/local/cuda, sm_90) + Serial host space
# openmptarget           build-omptarget/ Kokkos OpenMPTarget (OpenMP offload, clang++-14, sm_90 through the
#                                         ptxas/nvlink shim of scripts/kokkos-patches-openmptarget) + Serial
# --target T builds only target T of the project (repeatable; default: everything).
#
# Everything is cached: the trilinos tarball under ${SIEVELAB_CACHE:-~/.cache/sievelab}, the Kokkos
# source and install prefix under .deps/ (git-ignored). A second run only re-runs the incremental build.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BACKEND=serial
BUILD_TYPE=Release
DO_BUILD=1
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --backend) BACKEND="${2:?--backend needs serial, openmp, cuda or openmptarget}"; shift 2 ;;
    --backend=*) BACKEND="${1#--backend=}"; shift ;;
    --build-type) BUILD_TYPE="${2:?}"; shift 2 ;;
    --no-build) DO_BUILD=0; shift ;;
    --target) TARGETS+=(--target "${2:?--target needs a target name}"); shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$BACKEND" in serial|openmp|cuda|openmptarget) ;; *)
  echo "setup.sh: unknown backend '$BACKEND' (expected serial, openmp, cuda or openmptarget)" >&2; exit 2 ;;
esac

log() { printf '[setup] %s\n' "$*"; }
JOBS=$(nproc 2>/dev/null || echo 2)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

# ---------------------------------------------------------------- 1. Debian packages
# What each one is for is listed in README.md ("Libraries").
PACKAGES=(
  build-essential cmake dpkg-dev ca-certificates xz-utils pkg-config
  libgtest-dev libgmock-dev
  nlohmann-json3-dev libcli11-dev libtomlplusplus-dev
  libhdf5-dev libeigen3-dev libfftw3-dev
  libsvm-dev libsvm-tools liblbfgspp-dev libboost-dev
  libpng-dev libosmesa6-dev libopenvdb-dev ffmpeg gnuplot-nox
  python3 python3-numpy python3-sklearn
  libopenmpi-dev openmpi-bin
)
# OpenMP offload: clang 14 and its libomp/libomptarget with the NVPTX device runtime (docs/openmp-offload.md)
[ "$BACKEND" = openmptarget ] && PACKAGES+=(clang-14 libomp-14-dev)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SRC_LIST=/etc/apt/sources.list.d/sievelab-deb-src.sources
need_update=0
if ! grep -rqs "^Types:.*deb-src" /etc/apt/sources.list.d/ && ! grep -qs "^deb-src .*bookworm" /etc/apt/sources.list; then
  log "adding a deb-src entry for bookworm ($SRC_LIST)"
  $SUDO tee "$SRC_LIST" >/dev/null <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  need_update=1
fi
if [ ${#missing[@]} -gt 0 ] || [ $need_update -eq 1 ]; then
  log "apt-get update"
  $SUDO apt-get update -qq
fi
if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---------------------------------------------------------------- 2. Kokkos 3.4.01 source
CACHE=${SIEVELAB_CACHE:-$HOME/.cache/sievelab}
DEPS="$ROOT/.deps"
KSRC="$DEPS/kokkos-3.4.01-src"
mkdir -p "$CACHE" "$DEPS"
TARBALL="$CACHE/trilinos_13.2.0.orig.tar.gz"
if [ ! -s "$TARBALL" ]; then
  log "downloading Debian's trilinos 13.2 source (166 MB, once) into $CACHE"
  tmpdl=$(mktemp -d "$CACHE/dl.XXXXXX")
  (cd "$tmpdl" && apt-get source --download-only trilinos >/dev/null 2>&1) || {
    # apt-get source needs an updated list that includes the deb-src entry
    $SUDO apt-get update -qq
    (cd "$tmpdl" && apt-get source --download-only trilinos >/dev/null)
  }
  mv "$tmpdl"/trilinos_13.2.0.orig.tar.gz "$TARBALL"
  rm -rf "$tmpdl"
fi
shopt -s nullglob
PATCHES=("$ROOT"/scripts/kokkos-patches/*.patch)
PATCH_HASH=$( { echo v1; for p in "${PATCHES[@]}"; do cat "$p"; done; } | sha1sum | cut -c1-12)
if [ ! -f "$KSRC/.sievelab-stamp-$PATCH_HASH" ]; then
  log "extracting packages/kokkos and applying scripts/kokkos-patches"
  rm -rf "$KSRC" "$KSRC.tmp"
  mkdir -p "$KSRC.tmp"
  tar xzf "$TARBALL" -C "$KSRC.tmp" --strip-components=3 --wildcards '*/packages/kokkos/*'
  grep -q "3.4.01" "$KSRC.tmp/master_history.txt" || { echo "setup.sh: the trilinos tarball does not hold Kokkos 3.4.01" >&2; exit 1; }
  for p in "${PATCHES[@]}"; do
    patch -d "$KSRC.tmp" -p1 --quiet --forward < "$p" || { echo "setup.sh: patch $p does not apply" >&2; exit 1; }
  done
  touch "$KSRC.tmp/.sievelab-stamp-$PATCH_HASH"
  mv "$KSRC.tmp" "$KSRC"
fi

# ---------------------------------------------------------------- 3. Kokkos build for the backend
KPREFIX="$DEPS/kokkos-$BACKEND"
KBUILD="$DEPS/build-kokkos-$BACKEND"
KOPTS=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_STANDARD=17 -DKokkos_ENABLE_SERIAL=ON
       -DKokkos_ENABLE_TESTS=OFF -DKokkos_ENABLE_EXAMPLES=OFF -DBUILD_SHARED_LIBS=OFF
       -DCMAKE_POSITION_INDEPENDENT_CODE=ON)
case "$BACKEND" in
  openmp) KOPTS+=(-DKokkos_ENABLE_OPENMP=ON) ;;
  cuda)
    CUDA_HOME=${CUDA_HOME:-/usr/local/cuda}
    [ -x "$CUDA_HOME/bin/nvcc" ] || { echo "setup.sh: --backend cuda needs nvcc at $CUDA_HOME/bin/nvcc" >&2; exit 1; }
    export PATH="$CUDA_HOME/bin:$PATH"
    # CUDA_CONSTEXPR (--expt-relaxed-constexpr, passed on to dependents) lets kernels call
    # constexpr host functions such as std::max and std::numeric_limits<T>::max().
    # HOPPER90 and CUDA 13 support come from scripts/kokkos-patches/.
    KOPTS+=(-DKokkos_ENABLE_CUDA=ON -DKokkos_ENABLE_CUDA_LAMBDA=ON -DKokkos_ENABLE_CUDA_CONSTEXPR=ON
            -DKokkos_ARCH_HOPPER90=ON
            -DCMAKE_CXX_COMPILER="$KSRC/bin/nvcc_wrapper" -DCUDAToolkit_ROOT="$CUDA_HOME") ;;
  openmptarget)
    # clang 14 knows no sm_90 and embeds an nvlink'ed cubin: it compiles the device code for sm_80
    # (Kokkos_ARCH_AMPERE80 gives -Xopenmp-target -march=sm_80), and the shim's ptxas/nvlink (from CUDA 13)
    # assemble and link that PTX for sm_90. No Kokkos patch is needed to compile for this backend;
    # scripts/kokkos-patches/0006 sizes its range reductions' grid (speed). The same flags go to sievelab below.
    CUDA_HOME=${CUDA_HOME:-/usr/local/cuda}
    [ -x "$CUDA_HOME/bin/ptxas" ] || { echo "setup.sh: --backend openmptarget needs ptxas/nvlink at $CUDA_HOME/bin" >&2; exit 1; }
    command -v clang++-14 >/dev/null || { echo "setup.sh: --backend openmptarget needs clang++-14" >&2; exit 1; }
    SHIM="$DEPS/cuda-sm90-shim"
    [ -x "$SHIM/bin/ptxas" ] && [ -x "$SHIM/bin/nvlink" ] ||
      "$ROOT/scripts/kokkos-patches-openmptarget/make-cuda-sm90-shim.sh" "$SHIM" "$CUDA_HOME" >/dev/null
    OMPT_FLAGS="--cuda-path=$SHIM -Wno-unknown-cuda-version"
    OMPT_OPTS=(-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS="$OMPT_FLAGS"
               -DCMAKE_EXE_LINKER_FLAGS="$OMPT_FLAGS" -DCMAKE_SHARED_LINKER_FLAGS="$OMPT_FLAGS")
    KOPTS+=(-DKokkos_ENABLE_OPENMPTARGET=ON -DKokkos_ARCH_AMPERE80=ON "${OMPT_OPTS[@]}") ;;
esac
KOPT_HASH=$(printf '%s\n' "${KOPTS[@]}" "$PATCH_HASH" | sha1sum | cut -c1-12)
if [ ! -f "$KPREFIX/.sievelab-stamp-$KOPT_HASH" ]; then
  log "building Kokkos 3.4.01 ($BACKEND) into $KPREFIX (a few minutes, once)"
  rm -rf "$KBUILD" "$KPREFIX"
  cmake -S "$KSRC" -B "$KBUILD" -DCMAKE_INSTALL_PREFIX="$KPREFIX" "${KOPTS[@]}" >"$DEPS/kokkos-$BACKEND-configure.log" 2>&1 \
    || { tail -30 "$DEPS/kokkos-$BACKEND-configure.log" >&2; exit 1; }
  cmake --build "$KBUILD" -j "$JOBS" >"$DEPS/kokkos-$BACKEND-build.log" 2>&1 \
    || { tail -40 "$DEPS/kokkos-$BACKEND-build.log" >&2; exit 1; }
  cmake --install "$KBUILD" >/dev/null
  touch "$KPREFIX/.sievelab-stamp-$KOPT_HASH"
fi

# ---------------------------------------------------------------- 4. the project
[ $DO_BUILD -eq 1 ] || { log "Kokkos ($BACKEND) is in $KPREFIX"; exit 0; }
case "$BACKEND" in serial) BDIR="$ROOT/build" ;; openmptarget) BDIR="$ROOT/build-omptarget" ;; *) BDIR="$ROOT/build-$BACKEND" ;; esac
POPTS=(-DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DKokkos_ROOT="$KPREFIX" -DSIEVELAB_BACKEND="$BACKEND")
# CPU builds run where they are built: use the whole instruction set (FMA, AVX2). CUDA and OpenMPTarget
# binaries travel to the GPU machine, whose CPU may differ, so they stay generic.
case "$BACKEND" in cuda|openmptarget) ;; *) POPTS+=(-DSIEVELAB_NATIVE=ON) ;; esac
# CUDA: g++ stays the compiler; Kokkos's installed launcher sends only the targets that link Kokkos::kokkos
# through nvcc_wrapper (ml/ and toml++ code never see nvcc).
[ "$BACKEND" = cuda ] && POPTS+=(-DCMAKE_CXX_COMPILER=g++)
# OpenMPTarget: the whole project goes through clang 14 with the shim (Kokkos's exported flags add
# -fopenmp-targets=nvptx64-nvidia-cuda only to the targets that link Kokkos::kokkos).
[ "$BACKEND" = openmptarget ] && POPTS+=(-DCMAKE_C_COMPILER=clang-14 "${OMPT_OPTS[@]}")
log "building sievelab ($BACKEND, $BUILD_TYPE) in $BDIR"
cmake -S "$ROOT" -B "$BDIR" "${POPTS[@]}" >/dev/null
cmake --build "$BDIR" -j "$JOBS" "${TARGETS[@]}"
log "done: $BDIR/sievelab"
