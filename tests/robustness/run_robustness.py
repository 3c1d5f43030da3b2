#!/usr/bin/env python3
"""Bad-input handling of orgsim-run: each case builds its input (with
elfgen.py, no toolchain needed), runs orgsim-run on it and checks the exact
exit status documented in isa/run/orgsim_run.cc and the key parts of the
report on stderr. A crash (signal) or a sanitizer report always fails.

  run_robustness.py --orgsim-run PATH CASE...     (CASE "all": every case)
"""
import argparse
import os
import random
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import elfgen  # noqa: E402
from elfgen import words  # noqa: E402

# Exit statuses (isa/run/orgsim_run.cc).
EXIT_USAGE, EXIT_LOAD, EXIT_IDLE, EXIT_ILLEGAL, EXIT_TRAP = 125, 126, 131, 132, 133
EXIT_DOUBLE_FAULT, EXIT_MISALIGNED, EXIT_ACCESS, EXIT_RUNAWAY = 134, 135, 139, 152
FAULT_EXITS = {EXIT_IDLE, EXIT_ILLEGAL, EXIT_TRAP, EXIT_DOUBLE_FAULT, EXIT_MISALIGNED,
               EXIT_ACCESS, EXIT_RUNAWAY}

# The parts of every fault report: where, the bundle, the register dump.
REPORT = [r"^orgsim-run: .* at PC 0x[0-9a-f]{8}", r"^  insn: ", r"^  R0  [0-9a-f]{8}",
          r"^  P0  [0-9a-f]{8}", r"  SP  [0-9a-f]{8}", r"ASTAT [0-9a-f]{8}  RETS",
          r"^  SEQSTAT [0-9a-f]{8}  SYSCFG"]

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failure(Exception):
    pass


class Runner:
    def __init__(self, orgsim_run, workdir):
        self.orgsim_run = orgsim_run
        self.workdir = workdir

    def file(self, name, data):
        path = os.path.join(self.workdir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def run(self, args, status, expect=(), report=True):
        """Runs orgsim-run ARGS; checks the exit status and that each regex in
        `expect` (and the fault report parts when `report`) is on stderr."""
        cmd = [self.orgsim_run] + args
        try:
            r = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=120)
        except subprocess.TimeoutExpired:
            raise Failure("%s: timed out" % " ".join(cmd))
        err = r.stderr.decode("latin-1")
        where = "%s\n--- stderr ---\n%s" % (" ".join(cmd), err)
        if r.returncode < 0:
            raise Failure("killed by signal %d: %s" % (-r.returncode, where))
        for bad in ("AddressSanitizer", "runtime error:", "LeakSanitizer", "terminate called"):
            if bad in err:
                raise Failure("sanitizer or C++ runtime report: %s" % where)
        ok = r.returncode in status if isinstance(status, (set, frozenset)) else r.returncode == status
        if not ok:
            raise Failure("exit status %d, want %s: %s" % (r.returncode, status, where))
        patterns = list(expect) + (REPORT if report else [])
        for pat in patterns:
            if not re.search(pat, err, re.M):
                raise Failure("stderr lacks /%s/: %s" % (pat, where))
        if not report and "\n  R0  " in err:
            raise Failure("unexpected register dump for a load error: %s" % where)
        return r.returncode, err


def good_program():
    # NOP; NOP; EMUEXCPT;
    return elfgen.program(words(0x0000, 0x0000, 0x0025))


# --- files that cannot be loaded: 126, one line naming the problem ---------

@case
def truncated_header(t):
    path = t.file("trunc-header.elf", good_program()[:30])
    t.run([path], EXIT_LOAD, [r"^orgsim-run: .*trunc-header\.elf: file too short for an ELF header$"],
          report=False)


@case
def truncated_program_headers(t):
    path = t.file("trunc-phdr.elf", good_program()[:60])
    t.run([path], EXIT_LOAD, [r"program header table at 0x34 is outside the file$"], report=False)


@case
def truncated_segment(t):
    # The header and program header survive; the segment data does not.
    path = t.file("trunc-seg.elf", good_program()[:elfgen.EHDR_SIZE + elfgen.PHDR_SIZE + 2])
    t.run([path], EXIT_LOAD, [r"segment 0: data outside the file$"], report=False)


@case
def empty_file(t):
    path = t.file("empty.elf", b"")
    t.run([path], EXIT_LOAD, [r"empty\.elf: file too short for an ELF header$"], report=False)


@case
def missing_file(t):
    path = os.path.join(t.workdir, "does-not-exist.elf")
    t.run([path], EXIT_LOAD, [r"^orgsim-run: cannot open .*does-not-exist\.elf$"], report=False)


@case
def wrong_machine(t):
    image = elfgen.patch16(good_program(), elfgen.E_MACHINE, 40)  # EM_ARM
    path = t.file("arm.elf", image)
    t.run([path], EXIT_LOAD, [r"arm\.elf: not a Blackfin ELF file \(e_machine 40\)$"], report=False)


@case
def segment_outside_file(t):
    image = elfgen.patch32(good_program(), elfgen.PHDR0 + elfgen.P_OFFSET, 0x100000)
    path = t.file("seg-outside.elf", image)
    t.run([path], EXIT_LOAD, [r"seg-outside\.elf: segment 0: data outside the file$"],
          report=False)


@case
def segment_size_wraps(t):
    image = elfgen.patch32(good_program(), elfgen.PHDR0 + elfgen.P_FILESZ, 0xFFFFFFF0)
    image = elfgen.patch32(image, elfgen.PHDR0 + elfgen.P_MEMSZ, 0xFFFFFFF0)
    path = t.file("seg-huge.elf", image)
    t.run([path], EXIT_LOAD, [r"segment 0: data outside the file$"], report=False)


@case
def segment_in_unmapped_memory(t):
    image = elfgen.program(words(0x0025), base=0x20000000)  # above the 128 MiB of SDRAM
    path = t.file("seg-unmapped.elf", image)
    t.run([path], EXIT_LOAD,
          [r"seg-unmapped\.elf: segment at 0x20000000 \(size 0x2\) is not in mapped memory$"],
          report=False)


@case
def random_bytes(t):
    rng = random.Random(537)
    data = bytes(rng.randrange(256) for _ in range(4096))
    assert data[:4] != b"\x7fELF"
    path = t.file("random.bin", data)
    t.run([path], EXIT_LOAD, [r"random\.bin: not an ELF file$"], report=False)


@case
def random_bytes_with_elf_magic(t):
    rng = random.Random(538)
    data = b"\x7fELF\x01\x01\x01\x00" + bytes(rng.randrange(256) for _ in range(4088))
    data = elfgen.patch16(data, elfgen.E_MACHINE, elfgen.EM_BLACKFIN)
    data = elfgen.patch16(data, 16, elfgen.ET_EXEC)
    path = t.file("random-magic.bin", data)
    t.run([path], EXIT_LOAD, [r"random-magic\.bin: .*(outside the file|too small|program headers)"],
          report=False)


# --- programs that go wrong: the documented status and a full report -------

@case
def random_code(t):
    # 16 programs of 256 random halfwords, in both environments. Whatever
    # they do, the run must end with one of the fault statuses and a report.
    for seed in range(16):
        rng = random.Random(seed)
        code = words(*(rng.randrange(0x10000) for _ in range(256)))
        path = t.file("random-code-%d.elf" % seed, elfgen.program(code))
        for env in ("virtual", "operating"):
            t.run(["--environment", env, "--max-insns", "100000", path], FAULT_EXITS)


@case
def jump_to_unmapped(t):
    # P0.L = 0; P0.H = 0x2000; JUMP (P0);
    path = t.file("jump.elf", elfgen.program(words(0xe108, 0x0000, 0xe148, 0x2000, 0x0050)))
    t.run([path], EXIT_ACCESS,
          [r"^orgsim-run: unhandled exception 0x2c \(instruction fetch from unmapped memory"
           r" \(CPLB miss\)\) at PC 0x20000000$",
           r"^  P0  20000000", r"SEQSTAT 0000002c"])


@case
def load_from_unmapped(t):
    # P0.L = 0; P0.H = 0x2000; R0 = [P0];
    path = t.file("load.elf", elfgen.program(words(0xe108, 0x0000, 0xe148, 0x2000, 0x9100)))
    t.run([path], EXIT_ACCESS,
          [r"^orgsim-run: unhandled exception 0x26 .* at PC 0x00001008 <_start\+0x8>$",
           r"^  insn: 9100  R0 = \[P0\];$", r"SEQSTAT 00000026"])


@case
def misaligned_load(t):
    # P1.L = 0x1001; P1.H = 0; R0 = [P1];
    path = t.file("misaligned.elf", elfgen.program(words(0xe109, 0x1001, 0xe149, 0x0000, 0x9108)))
    t.run([path], EXIT_MISALIGNED,
          [r"^orgsim-run: unhandled exception 0x24 .* at PC 0x00001008 <_start\+0x8>$",
           r"^  insn: 9108  R0 = \[P1\];$", r"  P1  00001001", r"SEQSTAT 00000024"])


@case
def infinite_loop(t):
    # NOP; L: JUMP.S L;
    path = t.file("loop.elf", elfgen.program(words(0x0000, 0x2000)))
    t.run(["--max-insns", "1000", path], EXIT_RUNAWAY,
          [r"^orgsim-run: instruction limit reached \(runaway program\) at PC 0x00001002"
           r" <_start\+0x2>$", r"^  insn: 2000  JUMP\.S 0x1002;$"])


@case
def illegal_instruction(t):
    # NOP; NOP; .word 0x0001 (undefined)
    path = t.file("illegal.elf", elfgen.program(words(0x0000, 0x0000, 0x0001)))
    t.run([path], EXIT_ILLEGAL,
          [r"^orgsim-run: unhandled exception 0x21 \(undefined instruction\) at PC 0x00001004"
           r" <_start\+0x4>$", r"^  insn: 0001  ILLEGAL;$", r"SEQSTAT 00000021"])


@case
def double_fault(t):
    # Operating environment: EVT3 (0xFFE0200C) = the ILLEGAL below, then that
    # ILLEGAL: an exception at reset level, or in its own handler, is a double fault.
    #   P0.L = 0x200c; P0.H = 0xffe0; R0.L = 0x1014; R0.H = 0; [P0] = R0; CSYNC; .word 1
    code = words(0xe108, 0x200c, 0xe148, 0xffe0, 0xe100, 0x1014, 0xe140, 0x0000, 0x9300, 0x0023,
                 0x0001)
    path = t.file("double.elf", elfgen.program(code))
    t.run(["--environment", "operating", path], EXIT_DOUBLE_FAULT,
          [r"^orgsim-run: double fault: exception 0x21 \(undefined instruction\).* at PC 0x00001014"
           r" <_start\+0x14>$", r"^  insn: 0001  ILLEGAL;$"])


@case
def bad_command_line(t):
    t.run(["--max-insns", "lots", "x.elf"], EXIT_USAGE, [r"bad --max-insns 'lots'", r"^usage:"],
          report=False)
    t.run(["--engine", "turbo", "x.elf"], EXIT_USAGE,
          [r"--engine takes fast or reference, not 'turbo'", r"^usage:"], report=False)


def run_cases(cases, names, make_runner, failure=None):
    """Runs the named cases (["all"]: every one), each in a fresh temporary
    folder with make_runner(folder); prints PASS/FAIL lines and returns the
    exit status. Shared with run_platform_robustness.py."""
    failure = failure or Failure
    names = list(cases) if names == ["all"] else names
    failed = 0
    for name in names:
        if name not in cases:
            print("unknown case %s (known: %s)" % (name, " ".join(cases)))
            return 2
        with tempfile.TemporaryDirectory(prefix="orgsim-robust-") as tmp:
            try:
                cases[name](make_runner(tmp))
                print("PASS %s" % name)
            except failure as e:
                print("FAIL %s: %s" % (name, e))
                failed += 1
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--orgsim-run", required=True)
    ap.add_argument("cases", nargs="+")
    args = ap.parse_args()
    return run_cases(CASES, args.cases, lambda tmp: Runner(args.orgsim_run, tmp))


if __name__ == "__main__":
    sys.exit(main())
