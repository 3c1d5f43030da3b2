#!/usr/bin/env python3
"""Bad input for `orgsim run --firmware` (the SystemC platform): each case
makes its input with elfgen.py, runs the platform and checks the exact exit
status and the message: load errors and bad options fail before anything is
simulated, faults get the PC, the disassembled bundle and the registers.
A crash or a C++ runtime report always fails.

  run_platform_robustness.py --orgsim PATH CASE...     (CASE "all": every case)
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import elfgen  # noqa: E402
from elfgen import words  # noqa: E402
from run_robustness import run_cases  # noqa: E402

EXIT_USAGE, EXIT_LOAD, EXIT_IDLE, EXIT_ILLEGAL, EXIT_DOUBLE_FAULT = 125, 126, 131, 132, 134
REPORT = [r"^orgsim run: .* at PC 0x[0-9a-f]{8}", r"^  insn: ", r"^  R0  [0-9a-f]{8}",
          r"ASTAT [0-9a-f]{8}  RETS", r"^  SEQSTAT [0-9a-f]{8}  SYSCFG"]
CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failure(Exception):
    pass


class Runner:
    def __init__(self, orgsim, workdir):
        self.orgsim, self.workdir = orgsim, workdir

    def file(self, name, data):
        path = os.path.join(self.workdir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def run(self, args, status, expect=(), report=False, simulated=None):
        cmd = [self.orgsim, "run"] + args
        try:
            r = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=120)
        except subprocess.TimeoutExpired:
            raise Failure("%s: timed out" % " ".join(cmd))
        err = r.stderr.decode("latin-1")
        where = "%s\n--- stderr ---\n%s" % (" ".join(cmd), err)
        if r.returncode < 0:
            raise Failure("killed by signal %d: %s" % (-r.returncode, where))
        for bad in ("AddressSanitizer", "runtime error:", "terminate called", "Error: (E"):
            if bad in err:
                raise Failure("runtime report: %s" % where)
        if r.returncode != status:
            raise Failure("exit status %d, want %d: %s" % (r.returncode, status, where))
        for pat in list(expect) + (REPORT if report else []):
            if not re.search(pat, err, re.M):
                raise Failure("stderr lacks /%s/: %s" % (pat, where))
        if simulated is False and re.search(r"simulated [0-9.]+ s", err):
            raise Failure("a bad input was simulated: %s" % where)
        return err


def good_program():
    return elfgen.program(words(0x0000, 0x0000, 0x0025))  # NOP; NOP; EMUEXCPT


@case
def missing_file(t):
    path = os.path.join(t.workdir, "does-not-exist.elf")
    t.run(["--firmware", path], EXIT_LOAD, [r"^orgsim run: cannot open .*does-not-exist\.elf$"],
          simulated=False)


@case
def truncated_header(t):
    path = t.file("trunc.elf", good_program()[:30])
    t.run(["--firmware", path], EXIT_LOAD, [r"trunc\.elf: file too short for an ELF header$"],
          simulated=False)


@case
def unknown_option(t):
    path = t.file("ok.elf", good_program())
    t.run(["--firmware", path, "--frobnicate"], EXIT_USAGE,
          [r"^orgsim run: unknown option --frobnicate$", r"^usage: orgsim run"], simulated=False)


@case
def unknown_property(t):
    path = t.file("ok.elf", good_program())
    t.run(["--firmware", path, "--set", "module.core.quantun=2us"], EXIT_USAGE,
          [r"unknown property 'module\.core\.quantun' \(did you mean 'module\.core\.quantum'\?\)"],
          simulated=False)


@case
def bad_property_value(t):
    path = t.file("ok.elf", good_program())
    t.run(["--firmware", path, "--quantum", "lots"], EXIT_USAGE,
          [r"property module\.core\.quantum: 'lots' is not a time"], simulated=False)


@case
def bad_until(t):
    path = t.file("ok.elf", good_program())
    t.run(["--firmware", path, "--until", "soon"], EXIT_USAGE, [r"--until: 'soon' is not a time"],
          simulated=False)


@case
def missing_camera_source(t):
    path = t.file("ok.elf", good_program())
    t.run(["--firmware", path, "--camera", os.path.join(t.workdir, "no-such-image.png")],
          EXIT_USAGE, [r"no-such-image\.png"], simulated=False)


@case
def illegal_instruction(t):
    # Virtual environment: NOP; NOP; .word 0x0001 (undefined)
    path = t.file("illegal.elf", elfgen.program(words(0x0000, 0x0000, 0x0001)))
    t.run(["--firmware", path], EXIT_ILLEGAL,
          [r"^orgsim run: unhandled exception 0x21 \(undefined instruction\) at PC 0x00001004"
           r" <_start\+0x4>$", r"^  insn: 0001  ILLEGAL;$", r"SEQSTAT 00000021"], report=True)


@case
def double_fault(t):
    # Operating environment: EVT3 = an ILLEGAL, then that ILLEGAL (at reset level).
    code = words(0xe108, 0x200c, 0xe148, 0xffe0, 0xe100, 0x1014, 0xe140, 0x0000, 0x9300, 0x0023,
                 0x0001)
    path = t.file("double.elf", elfgen.program(code))
    t.run(["--firmware", path, "--environment", "operating"], EXIT_DOUBLE_FAULT,
          [r"^orgsim run: double fault: exception 0x21 \(undefined instruction\).* at PC 0x00001014"
           r" <_start\+0x14>$", r"^  insn: 0001  ILLEGAL;$"], report=True)


@case
def idle_forever(t):
    # Operating environment, at reset level with nothing enabled: IDLE; JUMP.S -2
    path = t.file("idle.elf", elfgen.program(words(0x0020, 0x2fff)))
    t.run(["--firmware", path, "--environment", "operating"], EXIT_IDLE,
          [r"^orgsim run: IDLE with nothing that can wake the core at PC 0x0000100[02]"],
          report=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("cases", nargs="+")
    args = ap.parse_args()
    return run_cases(CASES, args.cases, lambda tmp: Runner(args.orgsim, tmp), Failure)


if __name__ == "__main__":
    sys.exit(main())
