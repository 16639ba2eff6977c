#!/usr/bin/env bash
# Packs what the OpenMPTarget (OpenMP offload, clang 14) binaries need on the GPU machine, which has glibc and
# the NVIDIA driver but none of Debian's libraries, into one small OUTDIR/offload-runtime.tar.xz:
#   offload-runtime/lib/          libomp.so.5, libomptarget.so, libomptarget.rtl.cuda.so (clang 14's CUDA
#                                 plugin), a reduced libLLVM-14.so.1 (below), and every other shared library
#                                 the binaries and these need (ldd), except glibc's own and the GPU driver
#   offload-runtime/bin/omptarget stripped build-omptarget/tests/sievelab_dem_tests, build-omptarget/bench/bench_settle
#   offload-runtime/bin/cuda      stripped build-cuda/bench/bench_settle, if that exists (the CUDA comparison;
#                                 its libcudart.so.13 etc. go to lib/ as well), unless --no-cuda
#   offload-runtime/bin/offload_probe  loads the CUDA plugin alone and prints the devices it sees
#   offload-runtime/MANIFEST.txt  what is in it, where it came from, ldd as the GPU machine will see it
#
#   scripts/bundle-offload-runtime.sh OUTDIR [--no-cuda] [--full-llvm]
#
# Then carry OUTDIR (e.g. build-omptarget/travel) and run bench/gpu/run_device_offload.sh there.
#
# libLLVM: the CUDA plugin links Debian's libLLVM-14.so.1 (105 MB, and through it libz3, ICU and libxml2,
# 60 MB more) for 5 symbols only: identify_magic, MemoryBuffer::getMemBuffer/getMemBufferRef,
# ObjectFile::createELFObjectFile and DisableABIBreakingChecks, with which __tgt_rtl_is_valid_binary checks
# that an embedded image is an EM_CUDA ELF. This script links a libLLVM-14.so.1 of just these symbols (version
# LLVM_14) from llvm-14-dev's static archives (about 1 MB, needs only libstdc++ and libtinfo) and checks
# that the plugin, loaded with it, accepts the binaries' sm_90 image and rejects non-CUDA data, as with the
# full library. --full-llvm copies Debian's full libLLVM-14.so.1 and its dependencies instead.
#
# The plugin dlopens "libcuda.so" (unversioned). The GPU machine's driver usually provides only libcuda.so.1,
# so run_device_offload.sh links lib/libcuda.so to the machine's libcuda.so.1 after unpacking (never to
# CUDA's stubs/libcuda.so). The check at the end unpacks the tarball and verifies with `env -i ldd` that
# every dependency resolves inside the folder or to glibc.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUTDIR=""
WITH_CUDA=1
FULL_LLVM=0
for a in "$@"; do
  case "$a" in
    --no-cuda) WITH_CUDA=0 ;;
    --full-llvm) FULL_LLVM=1 ;;
    -h|--help) sed -n '2,28p' "$0"; exit 0 ;;
    -*) echo "bundle-offload-runtime.sh: unknown option $a" >&2; exit 2 ;;
    *) OUTDIR=$a ;;
  esac
done
[ -n "$OUTDIR" ] || { echo "usage: scripts/bundle-offload-runtime.sh OUTDIR [--no-cuda] [--full-llvm]" >&2; exit 2; }
log() { printf '[bundle] %s\n' "$*"; }
LLVM_LIB=/usr/lib/llvm-14/lib
OMPT_BDIR=${OMPT_BDIR:-$ROOT/build-omptarget}
CUDA_BDIR=${CUDA_BDIR:-$ROOT/build-cuda}
OMPT_EXES=("$OMPT_BDIR/tests/sievelab_dem_tests" "$OMPT_BDIR/bench/bench_settle")
for e in "${OMPT_EXES[@]}"; do
  [ -x "$e" ] || { echo "bundle-offload-runtime.sh: $e missing (scripts/setup.sh --backend openmptarget)" >&2; exit 1; }
done
for f in libomp.so.5 libomptarget.so libomptarget.rtl.cuda.so; do
  [ -e "$LLVM_LIB/$f" ] || { echo "bundle-offload-runtime.sh: $LLVM_LIB/$f missing (libomp-14-dev)" >&2; exit 1; }
done
CUDA_EXE=""
[ $WITH_CUDA -eq 1 ] && [ -x "$CUDA_BDIR/bench/bench_settle" ] && CUDA_EXE="$CUDA_BDIR/bench/bench_settle"

mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/offload-bundle.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
RT="$WORK/stage/offload-runtime"
mkdir -p "$RT/lib" "$RT/bin/omptarget"

# -------------------------------------------------------------- binaries (stripped copies)
for e in "${OMPT_EXES[@]}"; do strip -o "$RT/bin/omptarget/$(basename "$e")" "$e"; done
if [ -n "$CUDA_EXE" ]; then mkdir -p "$RT/bin/cuda"; strip -o "$RT/bin/cuda/bench_settle" "$CUDA_EXE"; fi

# The device image of each OpenMPTarget binary: sm_90 (the shim's work), and holding every kernel that the host
# code launches (else libomptarget cannot load it: see sievelab_device_library in CMakeLists.txt).
for e in "$RT"/bin/omptarget/*; do
  if ! python3 "$ROOT/scripts/kokkos-patches-openmptarget/check_offload_image.py" "$e" \
       --extract "$WORK/$(basename "$e").cubin" | sed "s|$RT/||; s/^/[bundle] /" | cut -c1-400; then
    echo "bundle-offload-runtime.sh: $e: its GPU image would not load (above)" >&2; exit 1
  fi
done

# -------------------------------------------------------------- the offload runtime and libLLVM
cp -L "$LLVM_LIB/libomp.so.5" "$LLVM_LIB/libomptarget.so" "$LLVM_LIB/libomptarget.rtl.cuda.so" "$RT/lib/"
if [ $FULL_LLVM -eq 0 ]; then
  mapfile -t SYMS < <(nm -D --undefined-only "$LLVM_LIB/libomptarget.rtl.cuda.so" | awk '/@LLVM_14/ {sub(/@LLVM_14/, "", $2); print $2}')
  { echo "LLVM_14 {"; echo "  global:"; printf '    %s;\n' "${SYMS[@]}"; echo "  local: *;"; echo "};"; } > "$WORK/llvm14.map"
  ARCHIVES=()
  for a in $(llvm-config-14 --link-static --libnames object 2>/dev/null); do ARCHIVES+=("$LLVM_LIB/$a"); done
  UNDEF=()
  for s in "${SYMS[@]}"; do UNDEF+=("-Wl,-u,$s"); done
  if [ ${#ARCHIVES[@]} -gt 0 ] && [ -e "${ARCHIVES[0]}" ] &&
     c++ -shared -s -o "$RT/lib/libLLVM-14.so.1" -Wl,-soname,libLLVM-14.so.1 -Wl,--version-script="$WORK/llvm14.map" \
       -Wl,--gc-sections -Wl,--as-needed "${UNDEF[@]}" -Wl,--start-group "${ARCHIVES[@]}" -Wl,--end-group \
       -lz -ltinfo -lpthread 2>"$WORK/llvm-link.log"; then
    LLVM_KIND="reduced: ${#SYMS[@]} symbols (${SYMS[*]}) linked from $(llvm-config-14 --link-static --libnames object | wc -w) static archives of llvm-14-dev"
    log "libLLVM-14.so.1 reduced to the plugin's ${#SYMS[@]} symbols: $(stat -c %s "$RT/lib/libLLVM-14.so.1") bytes"
  else
    cat "$WORK/llvm-link.log" >&2 || true
    log "WARNING: could not link a reduced libLLVM-14.so.1 (llvm-14-dev's static archives?); copying the full one"
    FULL_LLVM=1
  fi
fi
if [ $FULL_LLVM -eq 1 ]; then
  rm -f "$RT/lib/libLLVM-14.so.1"
  cp -L "$(ldd "$LLVM_LIB/libomptarget.rtl.cuda.so" | awk '/libLLVM-14/ {print $3}')" "$RT/lib/"
  LLVM_KIND="full: Debian's libLLVM-14.so.1"
fi

# -------------------------------------------------------------- every other dependency
# Resolved with the staged folder first, so that what is already staged (libLLVM above) is not copied again.
# Left out: glibc (the C library, libm, libpthread, libdl, librt, libresolv, the loader) and the GPU driver.
GLIBC_RE='/(libc|libm|libmvec|libpthread|libdl|librt|libresolv|libutil|ld-linux[^/]*)\.so'
for round in 1 2 3; do
  new=0
  while read -r lib; do
    [ -e "$RT/lib/$(basename "$lib")" ] && continue
    cp -L "$lib" "$RT/lib/"; new=1
  done < <(find "$RT/bin" "$RT/lib" -type f | while read -r f; do LD_LIBRARY_PATH="$RT/lib" ldd "$f" 2>/dev/null || true; done |
           awk '/=> \// {print $3}' | sort -u | grep -v "^$RT/" | grep -Ev "$GLIBC_RE|/libcuda\.so" || true)
  [ $new -eq 0 ] && break
done

# -------------------------------------------------------------- bin/offload_probe
# Loads the CUDA plugin as libomptarget does and prints what it sees: dlopen's error if it cannot be loaded
# (libomptarget skips such a plugin silently), the number of devices (0: no libcuda.so, or cuInit failed),
# and for each file argument whether the plugin accepts it as an image (1/0). run_device_offload.sh runs it
# first on the GPU machine; the check below runs it here on the binaries' images.
cat > "$WORK/offload_probe.c" <<'EOF'
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
typedef struct { void *ImageStart, *ImageEnd, *EntriesBegin, *EntriesEnd; } img_t;
int main(int argc, char **argv) {
  void *h = dlopen("libomptarget.rtl.cuda.so", RTLD_NOW | RTLD_LOCAL);
  if (!h) { printf("plugin dlopen failed: %s\n", dlerror()); return 1; }
  int (*ndev)(void) = (int (*)(void))dlsym(h, "__tgt_rtl_number_of_devices");
  int (*valid)(img_t *) = (int (*)(img_t *))dlsym(h, "__tgt_rtl_is_valid_binary");
  if (!ndev || !valid) { printf("plugin symbols missing\n"); return 1; }
  printf("devices %d\n", ndev());
  printf("valid ");
  for (int i = 1; i < argc; ++i) {
    FILE *f = fopen(argv[i], "rb");
    if (!f) { printf("?"); continue; }
    fseek(f, 0, SEEK_END); long n = ftell(f); rewind(f);
    char *b = malloc(n);
    if (fread(b, 1, n, f) != (size_t)n) { printf("?"); fclose(f); continue; }
    fclose(f);
    img_t im = {b, b + n, 0, 0};
    printf("%d", valid(&im));
  }
  printf("\n");
  return 0;
}
EOF
cc -O1 -s -o "$RT/bin/offload_probe" "$WORK/offload_probe.c" -ldl

# -------------------------------------------------------------- manifest and README
GLIBC_MAX=$(find "$RT/bin" "$RT/lib" -type f -exec objdump -T {} + 2>/dev/null | grep -o 'GLIBC_[0-9.]*' | sort -uV | tail -1)
{
  echo "offload-runtime for sievelab's OpenMPTarget build (scripts/bundle-offload-runtime.sh, $(date -u +%Y-%m-%dT%H:%MZ))"
  echo "source: $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null)$(git -C "$ROOT" diff --quiet 2>/dev/null || echo ' + uncommitted changes')"
  echo "compiler: $(clang++-14 --version | head -1); Kokkos 3.4.01 OpenMPTarget, AMPERE80 + sm_90 shim"
  echo "libLLVM-14.so.1: $LLVM_KIND"
  echo "needs on the target machine: glibc >= ${GLIBC_MAX#GLIBC_}, the NVIDIA driver's libcuda.so.1 (link lib/libcuda.so to it)"
  echo
  echo "files (bytes):"
  (cd "$RT" && find bin lib -type f | sort | while read -r f; do printf '  %-40s %10s\n' "$f" "$(stat -c %s "$f")"; done)
} > "$RT/MANIFEST.txt"
cat > "$RT/README.txt" <<'EOF'
Unpack, point LD_LIBRARY_PATH at lib/, and give the CUDA plugin an unversioned libcuda.so
(it dlopens "libcuda.so"; the driver usually has only libcuda.so.1). Never use CUDA's stubs/libcuda.so.
  tar xJf offload-runtime.tar.xz -C /tmp
  ln -sf "$(ldconfig -p | awk '/libcuda\.so\.1 / {print $NF; exit}')" /tmp/offload-runtime/lib/libcuda.so
  export LD_LIBRARY_PATH=/tmp/offload-runtime/lib OMP_TARGET_OFFLOAD=MANDATORY
  /tmp/offload-runtime/bin/omptarget/sievelab_dem_tests
LIBOMPTARGET_INFO=-1 prints what libomptarget does (kernel launches, mappings); clang 14's Debian build has
no LIBOMPTARGET_DEBUG output (release build). bench/gpu/run_device_offload.sh does all of this.
EOF

# -------------------------------------------------------------- the tarball
TAR="$OUTDIR/offload-runtime.tar.xz"
log "compressing (xz -9e)"
tar -C "$WORK/stage" --owner=0 --group=0 --sort=name -cf - offload-runtime | xz -9e -T1 > "$TAR.tmp"
mv "$TAR.tmp" "$TAR"

# -------------------------------------------------------------- check: unpack, resolve as the GPU machine will
CHK="$WORK/check"
mkdir -p "$CHK"
tar -C "$CHK" -xJf "$TAR"
U="$CHK/offload-runtime"
bad=0
{
  echo
  echo "ldd with only LD_LIBRARY_PATH=<unpacked>/lib (env -i), checked by the bundle script:"
  for f in "$U"/bin/*/* "$U"/bin/offload_probe "$U"/lib/*; do
    out=$(env -i LD_LIBRARY_PATH="$U/lib" /usr/bin/ldd -r "$f" 2>&1 || true)
    outside=$(printf '%s\n' "$out" | awk '/=> \// {print $3}' | grep -v "^$U/" | grep -Ev "$GLIBC_RE" || true)
    missing=$(printf '%s\n' "$out" | grep -E 'not found|undefined symbol' | grep -v 'libcuda' || true)
    rel=${f#"$U"/}
    if [ -n "$outside$missing" ]; then
      bad=1; echo "  $rel: PROBLEM"; printf '    %s\n' $outside; printf '%s\n' "$missing" | sed 's/^/    /'
    else
      echo "  $rel: all $(printf '%s\n' "$out" | grep -c '=> /') dependencies in the folder or glibc"
    fi
  done
} > "$WORK/ldd-check.txt"
cat "$WORK/ldd-check.txt" >> "$RT/MANIFEST.txt"

# The plugin, loaded from the unpacked folder with its libLLVM, must accept the binaries' device images and
# reject other data, as it does with Debian's full libLLVM (no GPU here: 0 devices).
cp /bin/true "$WORK/x86.elf"
head -c 65536 "$U/lib/libomp.so.5" | tail -c 4096 > "$WORK/junk.bin"
verdict=$(env -i LD_LIBRARY_PATH="$U/lib" "$U/bin/offload_probe" "$WORK"/*.cubin "$WORK/x86.elf" "$WORK/junk.bin" 2>&1 |
          tr '\n' ' ' || true)
ncub=$(ls "$WORK"/*.cubin | wc -l)
expect="valid $(printf '1%.0s' $(seq "$ncub"))00"
echo "plugin check (offload_probe: is_valid_binary of ${ncub} sm_90 image(s), an x86 ELF, non-ELF data): $verdict(expected $expect)" >> "$WORK/ldd-check.txt"
case "$verdict" in *"$expect"*) ;; *) bad=1 ;; esac
cat "$WORK/ldd-check.txt"
# the manifest beside the tarball (the copy inside was written before the check ran)
cp "$RT/MANIFEST.txt" "$OUTDIR/MANIFEST.txt"
tail -1 "$WORK/ldd-check.txt" >> "$OUTDIR/MANIFEST.txt"
unpacked=$(du -sb "$U" | cut -f1)
log "$TAR: $(stat -c %s "$TAR") bytes ($(du -h "$TAR" | cut -f1)); unpacked $unpacked bytes; $(ls "$U/lib" | wc -l) libraries"
[ $bad -eq 0 ] || { echo "bundle-offload-runtime.sh: the check failed (above)" >&2; exit 1; }
