#!/usr/bin/env python3
"""Organisms split over Open MPI ranks (`orgsim run CONFIG --ranks N`).

  same CONFIG UNTIL   the run on 1 and on 2 ranks: trace.json, ethernet.pcap,
                      usage.csv, the consoles and summary.json (less wall
                      time and speed) are byte-identical
  killed CONFIG       a rank killed mid-run: exit status 3, an error naming
                      the rank and its modules, valid partial outputs

usage: check_ranks.py --orgsim BIN --work DIR same|killed CONFIG [UNTIL]
"""
import argparse
import filecmp
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        fail("%s exited %d:\n%s" % (" ".join(cmd), p.returncode, p.stderr[-3000:]))
    return p


def same(args):
    outs = []
    for ranks in (1, 2):
        out = os.path.join(args.work, "ranks%d_%s" % (ranks, os.path.basename(args.config)))
        shutil.rmtree(out, ignore_errors=True)
        cmd = [args.orgsim, "run", args.config, "--until", args.until, "--out", out, "--quiet",
               "--set", "links.l1.drop=0.02"]
        if ranks > 1:
            cmd += ["--ranks", str(ranks)]
        run(cmd)
        outs.append(out)
    names = sorted(os.path.basename(p) for p in glob.glob(os.path.join(outs[0], "*")))
    names2 = sorted(os.path.basename(p) for p in glob.glob(os.path.join(outs[1], "*")))
    if names != names2:
        fail("different files: %s vs %s" % (names, names2))
    for name in names:
        if name in ("summary.json", "summary.txt"):
            continue
        if not filecmp.cmp(os.path.join(outs[0], name), os.path.join(outs[1], name), False):
            fail("%s differs between 1 and 2 ranks" % name)
    def summary(out):
        with open(os.path.join(out, "summary.json")) as f:
            return [l for l in f if "wall_seconds" not in l and "guest_mips" not in l]
    if summary(outs[0]) != summary(outs[1]):
        fail("summary.json differs between 1 and 2 ranks (beyond wall time and speed)")
    # The trace is written in time order (the watermark's promise).
    with open(os.path.join(outs[0], "trace.json")) as f:
        ts = [float(e["ts"]) for e in json.load(f)["traceEvents"] if "ts" in e]
    if any(b < a for a, b in zip(ts, ts[1:])):
        fail("trace.json is not in time order")
    with open(os.path.join(outs[1], "summary.txt")) as f:
        txt = f.read()
    if "rank 0: " not in txt or "rank 1: " not in txt:
        fail("summary.txt does not show the partition:\n" + txt)
    print("ok: %d files byte-identical on 1 and 2 ranks" % len(names))


def killed(args):
    out = os.path.join(args.work, "killed")
    shutil.rmtree(out, ignore_errors=True)
    cmd = [args.orgsim, "run", args.config, "--until", "60s", "--out", out, "--quiet",
           "--ranks", "2"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    pid_file = os.path.join(out, "pid.rank1.part")
    deadline = time.time() + 240
    victim = None
    # Kill rank 1 once both ranks are well under way (module 1's first image sent).
    while time.time() < deadline and p.poll() is None:
        console = os.path.join(out, "console-m1.txt")
        if os.path.exists(pid_file) and os.path.exists(console) and \
                "camera: sent frame=" in open(console).read():
            victim = int(open(pid_file).read())
            break
        time.sleep(0.2)
    if victim is None:
        p.kill()
        fail("the run did not get under way")
    os.kill(victim, signal.SIGKILL)
    _, err = p.communicate(timeout=240)
    if p.returncode != 3:
        fail("exit status %d after a killed rank (expected 3):\n%s" % (p.returncode, err[-3000:]))
    if "rank 1 (modules 2, 4)" not in err:
        fail("the error does not name rank 1 and its modules:\n" + err[-3000:])
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if not s["end"].startswith("lost rank 1") or not 0 < s["simulated_seconds"] < 60:
        fail("summary: %s" % s)
    with open(os.path.join(out, "trace.json")) as f:
        trace = json.load(f)["traceEvents"]
    end_us = s["simulated_seconds"] * 1e6
    late = [e for e in trace if "ts" in e and float(e["ts"]) >= end_us + 1e-6]
    if late or len(trace) < 100:
        fail("trace: %d events, %d after the completed time" % (len(trace), len(late)))
    t = subprocess.run(["tshark", "-r", os.path.join(out, "ethernet.pcap"), "-T", "fields",
                        "-e", "frame.len"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    if t.returncode != 0 or len(t.stdout.split()) != s["pcap"]["frames"] or not s["pcap"]["frames"]:
        fail("pcap: tshark %d, %d frames, summary %s" % (t.returncode, len(t.stdout.split()),
                                                        s["pcap"]))
    with open(os.path.join(out, "usage.csv")) as f:
        rows = f.read().splitlines()
    if rows[0].split(",")[0] != "module" or len(rows) < 2:
        fail("usage.csv: %s" % rows[:3])
    leftovers = glob.glob(os.path.join(out, "*.part"))
    if leftovers:
        fail("part files left: %s" % leftovers)
    print("ok: rank 1 killed at %.3f s simulated; outputs valid" % s["simulated_seconds"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=["same", "killed"])
    ap.add_argument("config")
    ap.add_argument("until", nargs="?", default="0.3s")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    same(args) if args.case == "same" else killed(args)


if __name__ == "__main__":
    main()
