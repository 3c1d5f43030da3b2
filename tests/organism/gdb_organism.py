#!/usr/bin/env python3
"""bfin-elf-gdb on one module of an organism (`orgsim run CONFIG --gdb 2=0`):
break at module 2's main, print argc and argv[1] (R0, R1), detach;
the organism then runs to its end. Usage: gdb_organism.py ORGSIM GDB CONFIG ELF WORK"""
import json
import os
import re
import subprocess
import sys

orgsim, gdb, config, elf, work = sys.argv[1:6]
out = os.path.join(work, "gdb")
sim = subprocess.Popen([orgsim, "run", config, "--until", "0.3s", "--out", out, "--quiet",
                        "--gdb", "2=0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
line = sim.stderr.readline()
m = re.search(r"module 2 waits for gdb on 127\.0\.0\.1:(\d+)", line)
if not m:
    sim.kill()
    sys.exit(f"no port announced: {line!r}")
cmds = ["set confirm off", f"target remote 127.0.0.1:{m.group(1)}", "break main", "continue",
        # main(argc, argv) on entry: R0 and R1 (the Blackfin C ABI).
        "print $r0", "print *(char **)($r1 + 4)", "detach"]
args = [gdb, "-nx", "-batch"]
for c in cmds:
    args += ["-ex", c]
args.append(elf)
g = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
_, err = sim.communicate(timeout=120)
print(g.stdout)
print("--- simulator stderr:\n" + err)
problems = [e for e in (r"Breakpoint 1, (0x[0-9a-f]+ in )?main \(", r"\$1 = 5",
                                      r'\$2 = 0x[0-9a-f]+( <[^>]*>)? "id=2"')
            if not re.search(e, g.stdout)]
if sim.returncode != 0:
    problems.append(f"simulator exit status 0 (got {sim.returncode})")
else:
    s = json.load(open(os.path.join(out, "summary.json")))
    if abs(s["simulated_seconds"] - 0.3) > 1e-9:
        problems.append("the run did not reach 0.3 s: %s" % s["simulated_seconds"])
    if "organism: id=2 role=worker" not in open(os.path.join(out, "console-m2.txt")).read():
        problems.append("module 2 did not start after the detach")
if problems:
    print("FAILED: " + "; ".join(problems))
    sys.exit(1)
print("gdb on an organism module passed")
