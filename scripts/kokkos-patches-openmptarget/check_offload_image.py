#!/usr/bin/env python3
"""Checks an OpenMPTarget (clang 14) executable's GPU image before it travels to the GPU.

    check_offload_image.py EXE [--arch sm_90] [--extract FILE]

1. The embedded device image(s): EM_CUDA ELFs (cubins); each must be for --arch (sm_90: the shim's work,
   make-cuda-sm90-shim.sh). An sm_80 cubin does not load on an H100/H200.
2. Every entry of the host's offload table (section omp_offloading_entries, which libomptarget hands to the
   CUDA plugin) must be a symbol of an embedded image: the plugin's load_binary looks each one up with
   cuModuleGetFunction / cuModuleGetGlobal, and one missing entry makes the whole image fail to load
   ("Loading '...' Failed", then "Unable to generate entries table"). This is what happens when a static
   library's kernels are left out of the device link (see sievelab_device_library in CMakeLists.txt).
--extract writes the first image to FILE (for a plugin check). Exit 0 when both hold, 1 otherwise, 2 for an
executable without offload code.
No cuobjdump is needed: this reads the ELF structures itself.
"""
import argparse
import struct
import sys

EM_CUDA = 190
SHT_NOBITS = 8
R_X86_64_RELATIVE = 8


def sections(data, base=0):
    shoff, = struct.unpack_from('<Q', data, base + 40)
    shentsize, shnum, shstrndx = struct.unpack_from('<HHH', data, base + 58)
    raw = [struct.unpack_from('<IIQQQQ', data, base + shoff + i * shentsize) for i in range(shnum)]
    strtab = base + raw[shstrndx][4]
    out = {}
    for name, typ, _flags, addr, off, size in raw:
        out[data[strtab + name: data.index(b'\0', strtab + name)].decode()] = (typ, addr, off, size)
    return out


def images(data):
    """(offset, sm, size) of each EM_CUDA ELF inside data."""
    found, pos = [], 0
    while True:
        pos = data.find(b'\x7fELF\x02\x01', pos)
        if pos < 0:
            return found
        if struct.unpack_from('<H', data, pos + 18)[0] == EM_CUDA:
            flags, = struct.unpack_from('<I', data, pos + 48)
            shoff, = struct.unpack_from('<Q', data, pos + 40)
            shentsize, shnum = struct.unpack_from('<HH', data, pos + 58)
            found.append((pos, (flags >> 8) & 0xff, shoff + shentsize * shnum))
        pos += 4


def entry_names(data):
    secs = sections(data)
    if 'omp_offloading_entries' not in secs:
        return []
    _, ent_addr, ent_off, ent_size = secs['omp_offloading_entries']
    relative = {}  # in a PIE the name pointers are R_X86_64_RELATIVE relocations (addend = address)
    if '.rela.dyn' in secs:
        _, _, off, size = secs['.rela.dyn']
        for i in range(0, size, 24):
            r_off, r_info, r_add = struct.unpack_from('<QQq', data, off + i)
            if r_info & 0xffffffff == R_X86_64_RELATIVE:
                relative[r_off] = r_add

    def file_offset(addr):
        for typ, a, off, size in secs.values():
            if typ != SHT_NOBITS and a and a <= addr < a + size:
                return off + addr - a
        raise KeyError(hex(addr))

    names = []
    for i in range(0, ent_size, 32):  # struct __tgt_offload_entry {addr, name, size, flags, reserved}
        ptr = relative.get(ent_addr + i + 8) or struct.unpack_from('<Q', data, ent_off + i + 8)[0]
        off = file_offset(ptr)
        names.append(data[off: data.index(b'\0', off)].decode(errors='replace'))
    return names


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('exe')
    ap.add_argument('--arch', default='sm_90')
    ap.add_argument('--extract')
    args = ap.parse_args()
    data = open(args.exe, 'rb').read()
    imgs = images(data)
    ok = bool(imgs)
    symbols = set()
    for pos, sm, size in imgs:
        ok &= f'sm_{sm}' == args.arch
        secs = sections(data, pos)
        if '.strtab' in secs:
            _, _, off, sz = secs['.strtab']
            symbols |= {s.decode(errors='replace') for s in data[pos + off: pos + off + sz].split(b'\0') if s}
    if args.extract and imgs:
        pos, _, size = imgs[0]
        open(args.extract, 'wb').write(data[pos: pos + size])
    names = entry_names(data)
    if not imgs and not names:
        print(f'{args.exe}: no offload code (host only)')
        return 2
    missing = [n for n in names if n not in symbols]
    ok &= not missing  # an image with no entries (host code that launches no kernel) loads too
    desc = ', '.join(f'sm_{sm} {size} B' for _, sm, size in imgs) or 'none'
    print(f'{args.exe}: device images: {desc}; {len(names)} offload entries, {len(names) - len(missing)} '
          f'in the image{"" if not missing else f", {len(missing)} MISSING"} -> {"ok" if ok else "NOT LOADABLE"}')
    for m in missing[:3]:
        print(f'  missing: {m[:160]}')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
