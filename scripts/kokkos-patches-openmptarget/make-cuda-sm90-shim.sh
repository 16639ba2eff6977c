#!/usr/bin/env bash
# Builds a "CUDA installation" for clang-14's OpenMP offload whose ptxas and nvlink turn sm_80 into sm_90.
#
#   scripts/kokkos-patches-openmptarget/make-cuda-sm90-shim.sh [SHIM_DIR=/tmp/cuda90] [CUDA_HOME=/usr/local/cuda]
#
# Why: Debian's clang 14 knows no sm_90 (its newest NVPTX device runtime is libomptarget-new-nvptx-sm_80.bc,
# its newest -march is sm_86), and its OpenMP offload embeds the nvlink'ed cubin, not PTX, so an sm_80 build
# cannot load on an H100/H200. clang compiles the device code to PTX for sm_80 (valid input for sm_90), and
# these wrappers have CUDA 13's ptxas/nvlink assemble and link that PTX for sm_90. Use with
#   clang++ ... -Xopenmp-target -march=sm_80 -fopenmp-targets=nvptx64-nvidia-cuda --cuda-path=SHIM_DIR
# (Kokkos: -DKokkos_ARCH_AMPERE80=ON and CMAKE_CXX_FLAGS / CMAKE_EXE_LINKER_FLAGS = --cuda-path=SHIM_DIR).
set -euo pipefail
SHIM=${1:-/tmp/cuda90}
CUDA=${2:-${CUDA_HOME:-/usr/local/cuda}}
[ -x "$CUDA/bin/ptxas" ] || { echo "no ptxas in $CUDA/bin" >&2; exit 1; }
mkdir -p "$SHIM/bin"
for d in include lib lib64 nvvm targets; do [ -e "$CUDA/$d" ] && ln -sfn "$CUDA/$d" "$SHIM/$d"; done
for t in ptxas nvlink; do
  cat > "$SHIM/bin/$t" <<W
#!/bin/sh
# sm_80 -> sm_90 (see make-cuda-sm90-shim.sh)
for a in "\$@"; do case "\$a" in sm_80) a=sm_90 ;; esac; set -- "\$@" "\$a"; shift; done
exec "$CUDA/bin/$t" "\$@"
W
  chmod +x "$SHIM/bin/$t"
done
for f in "$CUDA"/bin/*; do [ -e "$SHIM/bin/$(basename "$f")" ] || ln -s "$f" "$SHIM/bin/$(basename "$f")"; done
echo "$SHIM"
