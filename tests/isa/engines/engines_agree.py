#!/usr/bin/env python3
"""Runs one program on orgsim-run under both execution engines and requires
the same stdout, the same exit status and the same --stats report.

  engines_agree.py ORGSIM_RUN [orgsim-run options...] -- PROG.elf [args...]

Each given option set is run with `--stats --engine reference` and with
`--stats --engine fast` (docs/performance.md, "Fast engine"). --stats goes to
stderr with everything else orgsim-run reports, so stderr is compared whole.
Exit status: 0 when both agree, 1 when they differ, 125 for a bad command
line.
"""

import subprocess
import sys


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=3000)
    return p.returncode, p.stdout, p.stderr


def first_difference(a, b):
    la, lb = a.decode(errors="replace").splitlines(), b.decode(errors="replace").splitlines()
    for n, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {n + 1}:\n  reference: {x}\n  fast:      {y}"
    return f"lengths differ: reference {len(la)} lines, fast {len(lb)} lines"


def main(argv):
    if len(argv) < 4 or "--" not in argv:
        print(__doc__, file=sys.stderr)
        return 125
    sep = argv.index("--")
    orgsim_run, options, program = argv[1], argv[2:sep], argv[sep + 1:]
    if not program:
        print("engines_agree: no program after --", file=sys.stderr)
        return 125
    results = {}
    for engine in ("reference", "fast"):
        results[engine] = run([orgsim_run, "--stats", "--engine", engine] + options + program)
    (rc_r, out_r, err_r), (rc_f, out_f, err_f) = results["reference"], results["fast"]
    name = " ".join(options + program)
    ok = True
    if rc_r != rc_f:
        print(f"{name}: exit status reference {rc_r}, fast {rc_f}")
        ok = False
    if out_r != out_f:
        print(f"{name}: stdout differs, {first_difference(out_r, out_f)}")
        ok = False
    if err_r != err_f:
        print(f"{name}: stderr (--stats) differs, {first_difference(err_r, err_f)}")
        ok = False
    if b"bundles" not in err_r:
        print(f"{name}: no --stats report on stderr")
        ok = False
    if ok:
        stats = [l for l in err_r.decode(errors="replace").splitlines()
                 if l.split()[:1] in (["bundles"], ["cycles"])]
        print(f"{name}: both engines exit {rc_r}, {len(out_r)} bytes of stdout, "
              + ", ".join(" ".join(s.split()) for s in stats))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
