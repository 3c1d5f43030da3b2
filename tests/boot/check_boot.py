#!/usr/bin/env python3
"""Booting as the chip does (docs/platform.md "Boot ROM and LDR streams").

An LDR stream made by `orgsim ldr` from a firmware ELF (with the SDRAM init
block, and without) boots through the boot ROM model from the serial flash
(`--bmode spi`) and from the parallel flash (`--bmode flash`) with the same
console output and exit status as `orgsim run --firmware` of the ELF; the
SPI boot takes the time of its bytes at the boot SCK. Malformed streams (a
truncated one, a block past memory, a compressed block, no FINAL block)
end with the boot ROM's exit status 4 and a message naming the block.
"""
import argparse
import os
import re
import struct
import subprocess
import sys
import tempfile

BOOT_ERROR_EXIT = 4


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=240)
    return p.returncode, p.stdout, p.stderr


def header(address, count, flags):
    return struct.pack("<IIH", address, count, flags)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--init", required=True)
    a = ap.parse_args()
    failures = []

    def check(cond, what):
        print(("ok   " if cond else "FAIL ") + what)
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        ref_rc, ref_out, ref_err = run([a.orgsim, "run", "--firmware", a.elf])
        check(ref_out != "", "--firmware run prints its console output")
        plain = os.path.join(tmp, "plain.ldr")
        with_init = os.path.join(tmp, "init.ldr")
        rc, _, err = run([a.orgsim, "ldr", a.elf, "-o", plain])
        check(rc == 0, "orgsim ldr writes a stream " + err.strip())
        rc, _, err = run([a.orgsim, "ldr", a.elf, "--init", a.init, "-o", with_init])
        check(rc == 0, "orgsim ldr --init writes a stream " + err.strip())
        rc, show, _ = run([a.orgsim, "ldr", "--show", with_init])
        check(rc == 0 and "(resvect init)" in show and "final" in show.splitlines()[-1],
              "the stream has an init block and ends with FINAL")
        for image in (plain, with_init):
            for mode in ("spi", "flash"):
                rc, out, err = run([a.orgsim, "run", "--boot", image, "--bmode", mode])
                name = "%s --bmode %s" % (os.path.basename(image), mode)
                check(out == ref_out, name + ": same console output as --firmware")
                check(rc == ref_rc, name + ": exit status %d (--firmware %d)" % (rc, ref_rc))
                m = re.search(r"simulated ([0-9.]+) s", err)
                sim = float(m.group(1)) if m else 0.0
                if mode == "spi":
                    # SCK = 50 MHz / 266 at reset: 42.56 us a byte; the
                    # stream is loaded before the program starts.
                    low = os.path.getsize(image) * 42.56e-6
                    check(sim > low, name + ": boot time %.3f s covers %d bytes at SCK (%.3f s)"
                          % (sim, os.path.getsize(image), low))

        data = open(plain, "rb").read()
        bad = {
            "truncated": (data[:200], "runs past the end of the boot image"),
            "past memory": (header(0x10000000, 16, 0x0002) + bytes(16) +
                            header(0xFFA00000, 2, 0x8002) + b"\x00\x00",
                            "lies outside memory"),
            "compressed": (header(0xFFA00000, 4, 0x2002) + bytes(4),
                           "compressed blocks are not supported"),
            "no final": (header(0xFFA00000, 4, 0x0002) + bytes(4), "no FINAL block"),
        }
        for name, (stream, message) in bad.items():
            path = os.path.join(tmp, name.replace(" ", "_") + ".ldr")
            with open(path, "wb") as f:
                f.write(stream)
            for mode in ("spi", "flash"):
                rc, out, err = run([a.orgsim, "run", "--boot", path, "--bmode", mode])
                check(rc == BOOT_ERROR_EXIT and "boot failed" in err and message in err,
                      "%s stream, %s: exit %d, '%s'" % (name, mode, rc, message))
        rc, _, err = run([a.orgsim, "run", "--boot", os.path.join(tmp, "missing.ldr")])
        check(rc != 0 and "cannot read the boot image" in err, "a missing image is named")

    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
