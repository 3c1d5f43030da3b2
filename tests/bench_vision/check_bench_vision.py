#!/usr/bin/env python3
"""CTest orgsim_bench_vision: `orgsim bench vision` on a small kernel/size set.

Runs the command twice and checks the structure of its table and JSON, that
the simulated cycle counts are deterministic (identical in both runs, outputs
too), plausible (> 0, the 320x240 frame costs more than the 160x120 one), that
the L1 placement is measured where the frame fits and reported as skipped where
it does not, and that the thesis column shows the figure of figures.md 3.

A kernel that returns an error must make the command fail: in a copy of the
cross build's layout, vision_bench.elf is vision_bench_rc_fault.elf (the same
program with sobel's status forced to -3, OSV_ERR_SCRATCH); `orgsim bench
vision` and `orgsim trace record --bench vision` must exit 1 and name the
kernel, and write no trace. The real program in the same layout passes (the
layout is not what fails). (The timing baseline of the kernels is traces/vision_bench.trace,
checked by trace_check_vision_bench.)
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

KERNELS = "uyvy_to_grey,sobel,path_finder"
SIZES = ["160x120", "320x240"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(orgsim, args):
    p = subprocess.run([orgsim] + args, capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def bench(orgsim, json_path):
    rc, out, err = run(orgsim, ["bench", "vision", "--kernels", KERNELS, "--sizes", ",".join(SIZES),
                                "--placement", "sdram,l1", "--mhz", "500", "--json", json_path])
    if rc != 0:
        fail(f"orgsim bench vision exited {rc}\n{out}\n{err}")
    with open(json_path) as f:
        return out, json.load(f)


def kernel_error(orgsim, bfin, work):
    args = ["--kernels", "sobel", "--sizes", "160x120", "--placement", "sdram"]
    layout = os.path.join(work, "bfin")
    os.makedirs(os.path.join(layout, "firmware"), exist_ok=True)
    target = os.path.join(layout, "firmware", "vision_bench.elf")
    for program, want_rc in (("vision_bench.elf", 0), ("vision_bench_rc_fault.elf", 1)):
        shutil.copyfile(os.path.join(bfin, "firmware", program), target)
        rc, out, err = run(orgsim, ["bench", "vision", "--bfin-dir", layout] + args)
        if want_rc == 0:
            if rc != 0 or "(kernel status != 0)" in out:
                fail(f"{program} in the copied layout: bench vision exited {rc}\n{out}\n{err}")
        elif rc != 1 or "sobel 160x120 sdram returned status -3" not in err or \
                "(kernel status != 0)" not in out:
            fail(f"a kernel error should make bench vision exit 1 (got {rc}):\n{out}\n{err}")
        trace = os.path.join(work, f"rc{want_rc}.trace")
        if os.path.exists(trace):
            os.remove(trace)
        rc, out, err = run(orgsim, ["trace", "record", "--bench", "vision", "--bfin-dir", layout] +
                           args + ["--out", trace])
        if want_rc == 0:
            if rc != 0 or not os.path.exists(trace):
                fail(f"{program} in the copied layout: trace record exited {rc}: {err}")
        elif rc != 1 or "kernel sobel.160x120.sdram returned status -3" not in err or \
                os.path.exists(trace):
            fail(f"a kernel error should make trace record exit 1 (got {rc}): {err}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--bfin-dir", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)

    rc, out, _ = run(a.orgsim, ["bench", "--help"])
    if rc != 0 or "usage: orgsim bench vision" not in out or "--placement" not in out:
        fail("orgsim bench --help")
    rc, out, _ = run(a.orgsim, ["bench", "vision", "--list"])
    if rc != 0 or not all(k in out for k in KERNELS.split(",")):
        fail("orgsim bench vision --list does not list the kernels:\n" + out)
    rc, _, err = run(a.orgsim, ["bench", "vision", "--kernels", "no_such_kernel", "--sizes", "160x120"])
    if rc != 1 or "unknown kernel" not in err:
        fail(f"an unknown kernel should fail with status 1 (got {rc}): {err}")
    rc, _, _ = run(a.orgsim, ["bench", "vision", "--frobnicate"])
    if rc != 125:
        fail(f"a bad option should exit 125 (got {rc})")

    kernel_error(a.orgsim, a.bfin_dir, a.work)

    out1, j1 = bench(a.orgsim, os.path.join(a.work, "run1.json"))
    out2, j2 = bench(a.orgsim, os.path.join(a.work, "run2.json"))

    header = [l for l in out1.splitlines() if l.startswith("kernel")]
    if not header or not all(c in header[0] for c in ("size", "frame", "cycles", "ms", "FPS", "thesis (hardware)")):
        fail("table header missing:\n" + out1)
    if j1.get("mhz") != 500 or "results" not in j1 or "skipped_l1" not in j1:
        fail("JSON structure")

    res = {(r["kernel"], r["size"], r["placement"]): r for r in j1["results"]}
    res2 = {(r["kernel"], r["size"], r["placement"]): r for r in j2["results"]}
    skipped = {(s["kernel"], s["size"]) for s in j1["skipped_l1"]}
    # sdram everywhere; l1 for the grey 160x120 frame (19200 B) only.
    want = {(k, s, "sdram") for k in KERNELS.split(",") for s in SIZES} | {("sobel", "160x120", "l1")}
    want_skip = {(k, s) for k in KERNELS.split(",") for s in SIZES} - {("sobel", "160x120")}
    if set(res) != want:
        fail(f"measurements {sorted(res)} != expected {sorted(want)}")
    if skipped != want_skip:
        fail(f"skipped {sorted(skipped)} != expected {sorted(want_skip)}")

    for key, r in res.items():
        if r["cycles"] <= 0 or r["rc"] != 0:
            fail(f"{key}: cycles {r['cycles']} rc {r['rc']}")
        if abs(r["ms"] - r["cycles"] / 500e3) > 1e-6 or abs(r["fps"] - 500e6 / r["cycles"]) > 1e-3:
            fail(f"{key}: ms/FPS inconsistent with the cycles")
        if res2[key]["cycles"] != r["cycles"] or res2[key]["out"] != r["out"]:
            fail(f"{key}: not deterministic: {r['cycles']} vs {res2[key]['cycles']}")
        row = [l for l in out1.splitlines() if l.split()[:3] == list(key)]
        if len(row) != 1 or f"{r['cycles']:,}" not in row[0]:
            fail(f"{key}: table row missing or wrong")
        if key[0] == "path_finder" and key[1] == "320x240":
            if r["thesis"] is None or r["thesis"]["ms"] != 22 or "22 ms" not in row[0]:
                fail("path_finder 320x240 should carry the thesis' 22 ms")
        elif key[0] != "path_finder" and r["thesis"] is not None:
            fail(f"{key}: unexpected thesis figure")
    for k in KERNELS.split(","):
        small, big = res[(k, "160x120", "sdram")]["cycles"], res[(k, "320x240", "sdram")]["cycles"]
        if not big > 2 * small:
            fail(f"{k}: 320x240 ({big}) should cost clearly more than 160x120 ({small})")
    # same outputs, wherever the frame is
    if res[("sobel", "160x120", "l1")]["out"] != res[("sobel", "160x120", "sdram")]["out"]:
        fail("sobel: the L1 and SDRAM runs computed different outputs")
    print(out1)
    print(f"PASS: {len(res)} measurements, deterministic over two runs")


if __name__ == "__main__":
    main()
