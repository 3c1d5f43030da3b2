#!/usr/bin/env python3
"""Runs one firmware example of firmware/apps on the modelled BF537
(`orgsim run --firmware`) and checks its UART0 console output against what
the host computes for it (docs/firmware.md "Examples").

usage: check_firmware.py --orgsim ORGSIM --elf FILE.elf --example NAME
                         [--set KEY=VALUE]... [--until TIME]
"""
import argparse
import re
import subprocess
import sys
import zlib


class CheckFailed(Exception):
    pass


def expect(cond, what):
    if not cond:
        raise CheckFailed(what)


def lines_with(out, prefix):
    return [l[len(prefix):].strip() for l in out.splitlines() if l.startswith(prefix)]


def check_rt_hello(out, code, args=()):
    got = lines_with(out, "rt_hello:")
    expect(code == 3, f"exit code {code}, expected 3 (main's return value)")
    # argv[0] is the runtime's fixed program name, then the words passed
    # after `--`, in order.
    want_argv = ["firmware"] + list(args)
    expect(f"argc {len(want_argv)}" in got, f"argc line missing or not {len(want_argv)}")
    for k, a in enumerate(want_argv):
        expect(f"argv[{k}] '{a}'" in got, f"missing line 'rt_hello: argv[{k}] '{a}''")
    want_exact = [
        "cclk 500 MHz sclk 100 MHz",
        "ipend 0x8000 caches on",
        "malloc 1 MB ok, heap in SDRAM yes",
        "malloc 64 MB returned NULL",
        "EXCPT 5 handled 1 time(s)",
        "IVG14 handled 1 time(s)",
        "done",
    ]
    for w in want_exact:
        expect(w in got, f"missing line 'rt_hello: {w}'")
    ticks = [l for l in got if l.startswith("5 ticks of 1 ms took")]
    expect(len(ticks) == 1, "missing the tick line")
    us = int(ticks[0].split()[-2])
    # rt_tick_wait(5) starts anywhere within a tick: 4 to 5 ms.
    expect(4000 <= us <= 5100, f"5 ticks took {us} us, expected 4000-5100")


def check_pll_change(out, code):
    expect(code == 0, f"exit code {code}")
    rows = {}
    for l in lines_with(out, "pll:"):
        m = re.match(r"(\w+) cclk (\d+) sclk (\d+) cycles (\d+) ticks (\d+)$", l)
        if m:
            rows[m.group(1)] = [int(x) for x in m.groups()[1:]]
    expect(set(rows) == {"boot", "csel1", "msel10"}, f"phases {sorted(rows)}")
    clocks = {"boot": (500e6, 100e6), "csel1": (250e6, 100e6), "msel10": (250e6, 50e6)}
    for phase, (cclk, sclk) in clocks.items():
        got_cclk, got_sclk, cycles, ticks = rows[phase]
        expect((got_cclk, got_sclk) == (cclk, sclk),
               f"{phase}: clocks {got_cclk}/{got_sclk}, expected {cclk:.0f}/{sclk:.0f}")
        # The loop is 100000 one-cycle iterations plus a few cycles of call
        # and CYCLES reads, at any clock.
        expect(100000 <= cycles <= 100100, f"{phase}: {cycles} cycles, expected 100000-100100")
        # Its duration on the SCLK timer: cycles / CCLK * SCLK, plus the
        # two timer reads around it (a few SCLK cycles each).
        want = cycles / cclk * sclk
        expect(want <= ticks <= want + 40,
               f"{phase}: {ticks} SCLK ticks, expected {want:.0f} to {want + 40:.0f}")
    # The same cycles at every clock, up to an instruction-cache miss on the
    # way back from the loop (the first run).
    expect(abs(rows["boot"][2] - rows["csel1"][2]) <= 100 and
           abs(rows["boot"][2] - rows["msel10"][2]) <= 100, "cycle counts differ between phases")
    t = {p: rows[p][3] / rows[p][1] for p in rows}
    for p in ("csel1", "msel10"):
        ratio = t[p] / t["boot"]
        expect(abs(ratio - 2.0) < 0.01, f"{p}: the loop took {ratio:.4f} x the boot time, expected 2")
    expect("relocked yes" in lines_with(out, "pll:"), "PLL_STAT.PLL_LOCKED not set after the relock")
    expect("done" in lines_with(out, "pll:"), "no 'pll: done'")


def xorshift32_words(seed, n):
    x, out = seed, []
    for _ in range(n):
        x ^= (x << 13) & 0xFFFFFFFF
        x ^= x >> 17
        x ^= (x << 5) & 0xFFFFFFFF
        out.append(x)
    return out


def check_mdma_list(out, code):
    expect(code == 0, f"exit code {code}")
    words = xorshift32_words(0x1234567, 3072)
    raw = b"".join(w.to_bytes(4, "little") for w in words)
    l1 = raw[0:4096]
    halves = [int.from_bytes(raw[4096 + 2 * k:4098 + 2 * k], "little") for k in range(2048)]
    # element (i, j) of the 64 x 32 matrix read in order lands at [j][i]
    transposed = bytearray(4096)
    for i in range(64):
        for j in range(32):
            off = (j * 64 + i) * 2
            transposed[off:off + 2] = halves[i * 32 + j].to_bytes(2, "little")
    reversed_bytes = raw[8192:12288][::-1]
    want = "crc32 l1 %08x transposed %08x reversed %08x" % (
        zlib.crc32(l1), zlib.crc32(bytes(transposed)), zlib.crc32(reversed_bytes))
    got = lines_with(out, "mdma:")
    expect(any(l.startswith("status ok") for l in got), "DMA status not ok")
    expect(want in got, f"expected 'mdma: {want}'")


def check_emac_loopback(out, code):
    mac = bytes([0x02, 0x00, 0x5E, 0x10, 0x00, 0x01])
    crc, total = 0, 0
    for k in range(100):
        n = 60 + (k * 137) % (1514 - 60 + 1)
        frame = mac + mac + bytes([0x88, 0xB5]) + bytes((k + i * 7) & 0xFF for i in range(14, n))
        crc = zlib.crc32(frame, crc)
        total += n
    want = "100 frames, 100 ok, %d bytes, crc32 %08x" % (total, crc)
    expect(want in lines_with(out, "emac:"), f"expected 'emac: {want}'")
    expect(code == 0, f"exit code {code}")


def check_pwm_capture(out, code):
    expect(code == 0, f"exit code {code}")
    got = lines_with(out, "pwm:")
    for period, width in ((1000, 250), (100000, 99999), (33333, 1)):
        want = f"set period {period} width {width} measured period {period} width {width}"
        expect(want in got, f"expected 'pwm: {want}'")
    expect("done" in got, "no 'pwm: done'")


def check_camera_capture(out, code, expected_crc):
    got = lines_with(out, "camera:")
    expect("sensor PID 0x76 VER 0x73" in got, "OV7670 IDs not read (PID 0x76, VER 0x73)")
    want = f"frame 320x240 crc32 {expected_crc}"
    expect(want in got, f"expected 'camera: {want}' (the host's YUV422 of the picture)")
    expect(code == 0, f"exit code {code}")


def check_periph_check(out, code):
    expect(code == 0, f"exit code {code}")
    got = lines_with(out, "gpio:") + lines_with(out, "periph:")
    expect("port F data 0x00a0" in got, "GPIO set/clear/toggle: expected data 0x00a0")
    expect("software interrupt 1 time(s), pin 8 now 0" in got, "GPIO software interrupt")
    w = [l for l in lines_with(out, "wdog:") if l.startswith("expired after")]
    expect(len(w) == 1, "no watchdog line")
    us = int(w[0].split()[2])
    # 1 ms of SCLK plus the interrupt entry and two MMR writes
    expect(1000 <= us <= 1010, f"watchdog after {us} us, expected 1000-1010")
    r = [l for l in lines_with(out, "rtc:")]
    expect(len(r) == 1, "no RTC line")
    m = re.match(r"(\d+) seconds in (\d+) ms$", r[0])
    expect(m and int(m.group(1)) == 2, f"RTC: {r[0]}")
    expect(1999 <= int(m.group(2)) <= 2001, f"RTC: two seconds took {m.group(2)} ms of CCLK")
    expect("done" in got, "no 'periph: done'")


def check_rt_fault(out, code):
    expect(code == 0x70, f"exit code {code}, expected 0x70 (unexpected exception)")
    m = re.search(r"main at 0x([0-9a-f]{8})", out)
    expect(m, "no 'main at' line")
    main_addr = int(m.group(1), 16)
    r = re.search(r"\*\*\* unexpected exception: EXCAUSE 0x([0-9a-f]{8}) RETX 0x([0-9a-f]{8}) "
                  r"SEQSTAT 0x([0-9a-f]{8})", out)
    expect(r, "no exception report")
    excause, retx, seqstat = (int(g, 16) for g in r.groups())
    expect(excause == 0x24, f"EXCAUSE 0x{excause:x}, expected 0x24 (misaligned data access)")
    expect(seqstat & 0x3F == 0x24, f"SEQSTAT 0x{seqstat:x} does not hold EXCAUSE 0x24")
    expect(0 <= retx - main_addr < 256, f"RETX 0x{retx:08x} is not in main (0x{main_addr:08x})")
    expect("still running" not in out, "execution went on after the fault")


def check_spi_flash(out, code, image):
    expect(code == 0, f"exit code {code}")
    got = lines_with(out, "spi:")
    expect("flash id 202016 status 00" in got, "M25P32 JEDEC ID 20 20 16 / status 00 not read")
    data = open(image, "rb").read()
    want = "read 4096 bytes at 0x1000 crc32 %08x" % zlib.crc32(
        (data + b"\xff" * 0x2000)[0x1000:0x2000])
    expect(want in got, f"expected 'spi: {want}' (the image's bytes)")
    expect("page program status 00, 0 bytes differ" in got, "page program read back differs")


CHECKS = {
    "spi_flash": check_spi_flash,
    "rt_fault": check_rt_fault,
    "periph_check": check_periph_check,
    "camera_capture": check_camera_capture,
    "pwm_capture": check_pwm_capture,
    "emac_loopback": check_emac_loopback,
    "mdma_list": check_mdma_list,
    "rt_hello": check_rt_hello,
    "pll_change": check_pll_change,
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--example", required=True, choices=sorted(CHECKS))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--until", default="2s")
    ap.add_argument("--camera", help="still picture for the camera (orgsim run --camera)")
    ap.add_argument("--camera-expect", help="camera_expect: the host's checksum of the picture")
    ap.add_argument("--flash-image", help="file for the serial flash (module.spi_flash.image)")
    ap.add_argument("--arg", action="append", default=[],
                    help="a word of the firmware's command line (after --)")
    args = ap.parse_args()
    cmd = [args.orgsim, "run", "--firmware", args.elf, "--until", args.until]
    for s in args.set:
        cmd += ["--set", s]
    extra = ()
    if args.flash_image:
        cmd += ["--set", "module.spi_flash.image=" + args.flash_image]
        extra = (args.flash_image,)
    if args.camera:
        cmd += ["--camera", args.camera]
        host = subprocess.run([args.camera_expect, args.camera, "320", "240"],
                              stdout=subprocess.PIPE, text=True, check=True)
        m = re.match(r"crc32 ([0-9a-f]{8})$", host.stdout.strip())
        if not m:
            print(f"check_firmware: camera_expect printed {host.stdout!r}", file=sys.stderr)
            return 1
        extra = (m.group(1),)
    if args.arg:
        cmd += ["--"] + args.arg
        extra = (args.arg,)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          errors="replace", timeout=600)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    try:
        CHECKS[args.example](proc.stdout, proc.returncode, *extra)
    except CheckFailed as e:
        print(f"check_firmware: {args.example}: FAILED: {e}", file=sys.stderr)
        return 1
    print(f"check_firmware: {args.example}: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
