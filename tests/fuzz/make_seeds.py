#!/usr/bin/env python3
"""Generates the fuzzers' seed corpora (never committed):

  OUT/execute/  raw code: the .text of every assembled GNU sim test (.s) plus
                a few built-in snippets
  OUT/elf/      the linked test programs, plus a few tiny ELF files written
                by tests/robustness/elfgen.py

The suite is found as tests/isa/gnu_suite/run_suite.py finds it: the
installed $ORGSIM_TOOLCHAIN_DIR/share/orgsim/gdb-testsuite/bfin, then $REF,
then the bootstrap's source tree under ~/.cache/orgsim. Without a toolchain
or a suite only the built-in seeds are written.
"""
import argparse
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "robustness"))
import elfgen  # noqa: E402

MAX_CODE = 512  # bytes of code kept per execute seed (the -max_len of the runs)


def find_suite(toolchain):
    cands = [os.path.join(toolchain, "share", "orgsim", "gdb-testsuite", "bfin")]
    if os.environ.get("REF"):
        cands.append(os.path.join(os.environ["REF"], "gdb-13.1/sim/testsuite/bfin"))
    cache = os.environ.get("ORGSIM_CACHE", os.path.expanduser("~/.cache/orgsim"))
    if os.path.isdir(cache):
        for name in sorted(os.listdir(cache)):
            cands.append(os.path.join(cache, name, "tree", "gdb-13.1/sim/testsuite/bfin"))
    for c in cands:
        if os.path.isdir(c):
            return c
    return None


def put(directory, data):
    name = hashlib.sha1(data).hexdigest()
    with open(os.path.join(directory, name), "wb") as f:
        f.write(data)


def builtin_code():
    w = elfgen.words
    return [
        # R0 = 1; R1 = R0 + R0; P0 = 0x1000 (X); [P0] = R1; R2 = [P0];
        w(0x6008, 0x5040, 0xe128, 0x1000, 0x9301, 0x9102),
        # R0 = 3; LC0 = R0; LSETUP over two NOPs; EMUEXCPT;
        w(0x6018, 0x3c00, 0xe082, 0x0003, 0x0000, 0x0000, 0x0025),
        # MNOP || R0 = [P0] || NOP; ILLEGAL;
        w(0xc803, 0x1800, 0x9100, 0x0000, 0x0001),
        # P0 = 1; EXCPT 0; RTX; RTI;
        w(0x6808, 0x00a0, 0x0012, 0x0011),
        # Regressions (fuzz_execute findings, see docs/fuzzing.md): the
        # accumulator negate/abs encodings with aop = 2 read a nonexistent A2.
        w(0xc40e, 0x803f),
        w(0xc430, 0x8c06),
    ]


def builtin_elfs():
    w = elfgen.words
    # R0 = 0; P0 = 1; [--SP] = R0; R0 = SP; EXCPT 0;  (exit(0))
    exit0 = elfgen.program(w(0x6000, 0x6808, 0x0140, 0x3046, 0x00a0))
    loop = elfgen.program(w(0x0000, 0x2fff))
    ill = elfgen.program(w(0x0001))
    two = elfgen.build_elf([(0x1000, w(0x0025), None, elfgen.PF_R | elfgen.PF_X),
                            (0x8000, b"data", 0x40, elfgen.PF_R | elfgen.PF_W)], 0x1000,
                           [("_start", 0x1000, 2, elfgen.STT_FUNC),
                            ("buf", 0x8000, 0x40, elfgen.STT_OBJECT)])
    l1 = elfgen.program(w(0x0000, 0x0025), base=0xFFA00000)
    return [exit0, loop, ill, two, l1]


def suite_seeds(toolchain, suite, out_exec, out_elf):
    tools = {t: os.path.join(toolchain, "bin", "bfin-elf-" + t)
             for t in ("as", "ld", "objcopy", "nm")}
    if not all(os.path.exists(p) for p in tools.values()):
        print("make_seeds: no bfin-elf toolchain in %s; built-in seeds only" % toolchain)
        return 0
    count = 0
    tmp = tempfile.mkdtemp(prefix="orgsim-seeds-")
    try:
        for name in sorted(os.listdir(suite)):
            if not name.endswith(".s"):
                continue
            src = os.path.join(suite, name)
            obj, exe, text = (os.path.join(tmp, name + ext) for ext in (".o", ".x", ".bin"))
            quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if subprocess.run([tools["as"], "-I" + suite, "-o", obj, src], **quiet).returncode:
                continue
            if subprocess.run([tools["objcopy"], "-O", "binary", "-j", ".text", obj, text],
                              **quiet).returncode == 0:
                # The test's own code starts at _start, after testutils.inc's
                # pass/fail routines.
                nm = subprocess.run([tools["nm"], obj], stdout=subprocess.PIPE, text=True)
                start = 0
                for line in nm.stdout.splitlines():
                    f = line.split()
                    if len(f) == 3 and f[2] == "_start" and f[1] in "tT":
                        start = int(f[0], 16)
                with open(text, "rb") as f:
                    code = f.read()[start:start + MAX_CODE]
                if len(code) >= 2:
                    put(out_exec, code)
            if subprocess.run([tools["ld"], "-o", exe, obj], **quiet).returncode == 0:
                with open(exe, "rb") as f:
                    put(out_elf, f.read())
                count += 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return count


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--toolchain", default=os.environ.get("ORGSIM_TOOLCHAIN_DIR", ""))
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    out_exec = os.path.join(args.out, "execute")
    out_elf = os.path.join(args.out, "elf")
    for d in (out_exec, out_elf):
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
    for code in builtin_code():
        put(out_exec, code)
    for image in builtin_elfs():
        put(out_elf, image)
    suite = find_suite(args.toolchain) if args.toolchain else None
    n = 0
    if suite:
        n = suite_seeds(args.toolchain, suite, out_exec, out_elf)
    else:
        print("make_seeds: GNU sim test suite not found; built-in seeds only")
    print("make_seeds: %d suite programs; %d execute seeds, %d elf seeds" %
          (n, len(os.listdir(out_exec)), len(os.listdir(out_elf))))
    with open(os.path.join(args.out, "stamp"), "w") as f:
        f.write("%d\n" % n)


if __name__ == "__main__":
    main()
