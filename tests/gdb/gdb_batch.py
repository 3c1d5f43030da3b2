#!/usr/bin/env python3
"""bfin-elf-gdb against `orgsim run --gdb`: target remote, break at main,
next, print a local, a write watchpoint with its old and new values,
continue to the exit. Usage: gdb_batch.py ORGSIM GDB ELF"""
import re
import subprocess
import sys

orgsim, gdb, elf = sys.argv[1:4]
sim = subprocess.Popen([orgsim, "run", "--firmware", elf, "--gdb", "0", "--quiet"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
line = sim.stderr.readline()
m = re.search(r"127\.0\.0\.1:(\d+)", line)
if not m:
    sim.kill()
    sys.exit(f"no port announced: {line!r}")
port = m.group(1)
cmds = ["set confirm off", f"target remote 127.0.0.1:{port}", "break main", "continue", "next",
        "print local", "watch counter", "continue", "print counter", "delete", "continue"]
args = [gdb, "-nx", "-batch"]
for c in cmds:
    args += ["-ex", c]
args.append(elf)
g = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
out, err = sim.communicate(timeout=60)
print(g.stdout)
print("--- simulator stdout:\n" + out + "--- simulator stderr:\n" + err)
expect = [
    r"Breakpoint 1, main \(\) at .*gdb_target\.c:\d+",
    r"\$1 = 6",
    r"[Ww]atchpoint 2: counter",
    r"Old value = 0\s+New value = 36",
    r"\$2 = 36",
    r"\[Inferior 1 \(Remote target\) exited normally\]",
]
missing = [e for e in expect if not re.search(e, g.stdout)]
if "counter 149" not in out:
    missing.append("program output 'counter 149'")
if sim.returncode != 0:
    missing.append(f"simulator exit status 0 (got {sim.returncode})")
if missing:
    print("FAILED: missing " + "; ".join(missing))
    sys.exit(1)
print("gdb batch test passed")
