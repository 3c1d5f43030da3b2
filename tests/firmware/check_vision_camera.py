#!/usr/bin/env python3
"""The vision bench's kernels on camera frames (firmware/apps/vision_camera)
against the host (docs/vision.md "Camera frames").

Runs vision_camera.elf on the modelled BF537 with the platform's default
camera source (`orgsim run --list-properties` names it: the opencv-doc
samples, one picture per frame in turn), reads which two pictures the
firmware captured (CRC-32 of each UYVY frame), runs vision_camera_host on
the host's conversion of the same two pictures, and requires every kernel's
result line to be the same (status, bytes placed, output digest; the
cycles only on the platform, where each must be positive).

usage: check_vision_camera.py --orgsim ORGSIM --elf vision_camera.elf --host vision_camera_host
"""
import argparse
import re
import subprocess
import sys

KERNELS = 23  # vision_bench.c's KERNELS table


class CheckFailed(Exception):
    pass


def expect(cond, what):
    if not cond:
        raise CheckFailed(what)


def results(out):
    """kernel -> (rc, l1, ext, out) and kernel -> cycles of the vb lines."""
    res, cycles = {}, {}
    for line in out.splitlines():
        m = re.match(r"vb (\S+) 320x240 sdram cycles (\d+) rc (-?\d+) l1 (\d+) ext (\d+) out ([0-9a-f]{8})$",
                     line)
        if m:
            res[m.group(1)] = m.groups()[2:]
            cycles[m.group(1)] = int(m.group(2))
    return res, cycles


def frame_crcs(out):
    return [m.group(1) for m in re.finditer(r"^vbc frame \d crc32 ([0-9a-f]{8})$", out, re.M)]


def host_run(host, source, first, second):
    p = subprocess.run([host, source, str(first), str(second)], stdout=subprocess.PIPE, text=True,
                       timeout=300)
    expect(p.returncode == 0, f"vision_camera_host exited {p.returncode}")
    return p.stdout


def check(args):
    props = subprocess.run([args.orgsim, "run", "--list-properties"], stdout=subprocess.PIPE,
                           text=True, check=True).stdout
    m = re.search(r"^module\.camera\.source\s+(\S+)", props, re.M)
    expect(m, "orgsim run --list-properties names no module.camera.source")
    source = m.group(1)

    proc = subprocess.run([args.orgsim, "run", "--firmware", args.elf, "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          errors="replace", timeout=900)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    expect(proc.returncode == 0, f"exit code {proc.returncode}")
    expect("vbc sensor PID 0x76 VER 0x73" in proc.stdout, "OV7670 IDs not read (PID 0x76, VER 0x73)")
    got = frame_crcs(proc.stdout)
    expect(len(got) == 2, f"{len(got)} frame checksums printed, expected 2")
    expect(got[0] != got[1], "both captures show the same picture (the source alternates two)")

    host = host_run(args.host, source, 0, 1)
    want = frame_crcs(host)
    if got == want[::-1]:
        host = host_run(args.host, source, 1, 0)
        want = frame_crcs(host)
    expect(got == want,
           f"captured frames {got} are not the host's conversion of {source} (frames 0, 1: {want})")

    fw, fw_cycles = results(proc.stdout)
    ref, _ = results(host)
    expect(len(ref) == KERNELS, f"the host printed {len(ref)} kernels, expected {KERNELS}")
    expect(set(fw) == set(ref), f"kernels missing on the platform: {sorted(set(ref) - set(fw))}")
    bad = [k for k in sorted(ref) if fw[k] != ref[k]]
    for k in bad:
        print(f"check_vision_camera: {k}: platform rc/l1/ext/out {fw[k]}, host {ref[k]}",
              file=sys.stderr)
    expect(not bad, f"{len(bad)} kernel(s) differ from the host")
    expect(all(c > 0 for c in fw_cycles.values()), "a kernel measured 0 cycles")
    return len(ref)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--host", required=True)
    args = ap.parse_args()
    try:
        n = check(args)
    except CheckFailed as e:
        print(f"check_vision_camera: FAILED: {e}", file=sys.stderr)
        return 1
    print(f"check_vision_camera: ok, {n} kernels equal to the host's on the captured frames")
    return 0


if __name__ == "__main__":
    sys.exit(main())
