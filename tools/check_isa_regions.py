#!/usr/bin/env python3
"""Checks that the instruction-set translation units of the world query and of the triangle-mesh
query compiled only their own code for their instruction set (CSC8503Common/World/Query/
QueryPathUnit.inl and CSC8503Common/Collision/TriangleMeshPathUnit.inl say how they are made).

Usage: check_isa_regions.py OBJECT...   (every object of the CSC8503World and CSC8503Collision
libraries; the ones named QueryPathAVX2.cpp.o, QueryPathAVX512.cpp.o (ncl_add_query_path),
TriangleMeshPathAVX2.cpp.o or TriangleMeshPathAVX512.cpp.o (ncl_add_mesh_path), which CMake
generates, are checked, the rest ignored)

A function the linker may share with other files (a global or weak symbol: an inline function
or a template instantiation emitted out of line) must hold no AVX instruction unless it belongs
to the path's own namespace (WorldQueryAVX2::, WorldQueryAVX512::, MeshQueryAVX2::,
MeshQueryAVX512::): the linker keeps one copy of each shared function for the whole program, and
an AVX copy would run on a CPU without AVX.
As a control, the path's own functions must use the path's registers (ymm for AVX2, the mask
registers k0-k7 for AVX-512), so the check sees what it is looking for.

Exit 0: clean; 1: a shared function compiled for the instruction set, or a path without its
instructions; 2: bad usage, no such object, or objdump/nm failed.
"""
import re
import subprocess
import sys

PATHS = {"QueryPathAVX2": ("WorldQueryAVX2::", "%ymm"), "QueryPathAVX512": ("WorldQueryAVX512::", "%k"),
         "TriangleMeshPathAVX2": ("MeshQueryAVX2::", "%ymm"), "TriangleMeshPathAVX512": ("MeshQueryAVX512::", "%k")}
AVX_OPERAND = re.compile(r"%[xyz]mm(1[6-9]|2[0-9]|3[01])\b|%[yz]mm\d+|%k[0-7]\b")


def run(args):
    try:
        return subprocess.run(args, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"check_isa_regions: {' '.join(args)}: {e}", file=sys.stderr)
        sys.exit(2)


def functions(obj):
    """{demangled name: [instruction lines]} from objdump."""
    out, name = {}, None
    for line in run(["objdump", "-d", "-C", "--no-show-raw-insn", obj]).splitlines():
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            name = m.group(1)
            out[name] = []
        elif name and "\t" in line:
            out[name].append(line.split("\t", 1)[1].strip())
    return out


def shared_names(obj):
    """Demangled names of the functions defined with global or weak binding."""
    names = set()
    for line in run(["nm", "-C", "--defined-only", obj]).splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1] in ("T", "W", "V"):
            names.add(parts[2])
    return names


def is_avx(instruction):
    mnemonic = instruction.split()[0] if instruction.split() else ""
    return (mnemonic.startswith("v") and mnemonic not in ("verr", "verw")) or AVX_OPERAND.search(instruction)


def check(obj, namespace, register):
    problems = []
    funcs = functions(obj)
    shared = shared_names(obj)
    own_uses_register = False
    for name, body in funcs.items():
        if namespace in name:
            own_uses_register = own_uses_register or any(register in i for i in body)
            continue
        base = name.split(" [clone")[0]
        if base not in shared:
            continue  # local to this file: only this file's own code calls it
        bad = [i for i in body if is_avx(i)]
        if bad:
            problems.append(f"{obj}: shared function compiled for the instruction set: {name}: {bad[0]}")
    if not own_uses_register:
        problems.append(f"{obj}: no function of {namespace} uses {register} registers: is the target region gone?")
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    problems, checked = [], 0
    for obj in argv[1:]:
        for stem, (namespace, register) in PATHS.items():
            if re.search(r"(^|[/\\])" + stem + r"\.cpp\.o(bj)?$", obj):
                checked += 1
                problems += check(obj, namespace, register)
    if checked == 0:
        print("check_isa_regions: none of the objects is an instruction-set unit "
              "(QueryPathAVX2/AVX512, TriangleMeshPathAVX2/AVX512)", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if not problems:
        print(f"check_isa_regions: {checked} instruction-set objects, shared functions all baseline")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
