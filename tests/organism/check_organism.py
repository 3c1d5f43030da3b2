#!/usr/bin/env python3
"""Whole organisms through `orgsim run CONFIG.yaml` (issue acceptance).

Each case runs real organism_node firmware on simulated BF537 modules and
checks the outputs: consoles, trace.json markers, ethernet.pcap through
tshark, summary.json, usage.csv.

usage: check_organism.py --orgsim BIN --configs DIR --work DIR CASE
"""
import argparse
import filecmp
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

MACS = {1: "3a:15:02:56:44:41", 2: "3a:15:02:56:44:42", 3: "3a:15:02:56:44:43",
        4: "3a:15:02:56:44:44"}


class Failure(Exception):
    pass


def check(cond, message):
    if not cond:
        raise Failure(message)


def run(args, out, *extra, expect=0):
    if os.path.exists(out):
        shutil.rmtree(out)
    cmd = [args.orgsim, "run"] + list(extra) + ["--out", out, "--quiet"]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != expect:
        raise Failure("%s exited %d (expected %d)\nstderr:\n%s" %
                      (" ".join(cmd), p.returncode, expect, p.stderr[-3000:]))
    return p


def load(out, name):
    with open(os.path.join(out, name)) as f:
        return json.load(f) if name.endswith(".json") else f.read()


def markers(out, name):
    """(pid, ts in seconds, value) of every marker instant named `name`."""
    events = load(out, "trace.json")["traceEvents"]
    return [(e["pid"], float(e["ts"]) / 1e6, e["args"]["value"]) for e in events
            if e.get("ph") == "i" and e.get("tid") == 2 and e.get("name") == name]


def tshark(path, *fields, display_filter=None):
    cmd = ["tshark", "-r", path, "-T", "fields"]
    for f in fields:
        cmd += ["-e", f]
    if display_filter:
        cmd += ["-Y", display_filter]
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    except FileNotFoundError:
        raise Failure("tshark is not installed (tools/bootstrap installs it)")
    check(p.returncode == 0, "tshark cannot read %s: %s" % (path, p.stderr))
    return [line.split("\t") for line in p.stdout.splitlines() if line]


def table_at(console, t):
    """The neighbour lines a module printed at simulated second t."""
    rows = {}
    for line in console.splitlines():
        m = re.match(r"t=%s nb id=(\d+) mac=(\S+) role=(\S+) active=(\d)" % re.escape(t), line)
        if m:
            rows[int(m.group(1))] = (m.group(2), m.group(3), int(m.group(4)))
    return rows


def case_discovery(args):
    """Four modules discover each other within 1 s with the configured MACs."""
    out = os.path.join(args.work, "discovery")
    # Module 4 at 250/125 MHz: the runtime must program the PLL the
    # configuration asks for (pll= on its command line), not its default.
    run(args, out, os.path.join(args.configs, "organism4.yaml"), "--until", "1.05s",
        "--set", "modules.1.args=master=1 send_to=2 frames=1",
        "--set", "modules.4.cclk=250MHz", "--set", "modules.4.sclk=125MHz")
    clocks = {m["id"]: (m["cclk_hz"], m["sclk_hz"]) for m in load(out, "summary.json")["modules"]}
    check(clocks == {1: (500000000, 100000000), 2: (500000000, 100000000),
                     3: (500000000, 100000000), 4: (250000000, 125000000)},
          "clocks at the end: %s" % clocks)
    roles = {1: "camera", 2: "worker", 3: "worker", 4: "worker"}
    for me in range(1, 5):
        rows = table_at(load(out, "console-m%d.txt" % me), "1.000")
        want = {i: (MACS[i], roles[i], 1) for i in range(1, 5) if i != me}
        check(rows == want, "module %d's table at 1 s is %s, expected %s" % (me, rows, want))
    found = {}
    for pid, ts, value in markers(out, "nb_active"):
        found.setdefault(pid, set()).add(value)
        check(ts < 1.0, "module %d saw %d only at %.6f s" % (pid, value, ts))
    check(found == {m: {1, 2, 3, 4} - {m} for m in range(1, 5)}, "nb_active markers: %s" % found)


def case_power_fault(args):
    """Module 3 off at 3 s: inactive for the others in [5.0, 5.2] s; back after power-on."""
    out = os.path.join(args.work, "power_fault")
    run(args, out, os.path.join(args.configs, "power_fault.yaml"))
    inactive = markers(out, "nb_inactive")
    by = {pid: ts for pid, ts, value in inactive if value == 3}
    check(sorted(by) == [1, 2, 4], "modules marking 3 inactive: %s" % inactive)
    for pid, ts in by.items():
        check(5.0 <= ts <= 5.2, "module %d marked 3 inactive at %.6f s" % (pid, ts))
    back = {pid: ts for pid, ts, value in markers(out, "nb_active") if value == 3 and ts > 5.5}
    check(sorted(back) == [1, 2, 4], "modules seeing 3 again after 5.5 s: %s" % back)
    for pid, ts in back.items():
        check(ts < 6.5, "module %d saw 3 again only at %.6f s" % (pid, ts))
    summary = load(out, "summary.json")
    check([f["fault"] for f in summary["faults"]] == ["power_off 3", "power_on 3"],
          "faults in summary: %s" % summary["faults"])
    m3 = [m for m in summary["modules"] if m["id"] == 3][0]
    check(m3["power_cycles"] == 1 and m3["powered"], "module 3 in summary: %s" % m3)
    rows = table_at(load(out, "console-m1.txt"), "6.000")
    check(rows.get(3) == (MACS[3], "worker", 1), "module 1's table at 6 s: %s" % rows)


def image_run(args, out, seed, drop="0.01"):
    return run(args, out, os.path.join(args.configs, "organism4.yaml"), "--until", "1.2s",
               "--seed", str(seed),
               "--set", "modules.1.args=master=1 send_to=2 frames=2",
               "--set", "links.l1.drop=" + drop, "--set", "links.l2.drop=" + drop)


def sent_and_received(out):
    sent = re.findall(r"camera: sent frame=(\d+) to=2 len=(\d+) crc32=([0-9a-f]+) ms=\d+ "
                      r"retransmits=(\d+)", load(out, "console-m1.txt"))
    got = re.findall(r"worker: received n=(\d+) from=1 type=\d+ len=(\d+) crc32=([0-9a-f]+)",
                     load(out, "console-m2.txt"))
    return sent, got


def case_image_loss(args):
    """A 320x240 YUV422 image arrives bit-identical through 1 % frame loss."""
    out = os.path.join(args.work, "image_loss")
    image_run(args, out, seed=1)
    sent, got = sent_and_received(out)
    check(len(sent) == 2 and len(got) == 2, "sent %s, received %s" % (sent, got))
    for (n, slen, scrc, _), (m, rlen, rcrc) in zip(sent, got):
        check(slen == rlen == str(320 * 240 * 2) and scrc == rcrc,
              "frame %s: sent %s bytes crc %s, received %s bytes crc %s" %
              (n, slen, scrc, rlen, rcrc))
    retransmits = sum(int(s[3]) for s in sent)
    check(retransmits > 0, "no retransmission with 1 % loss")
    summary = load(out, "summary.json")
    links = {l["name"]: l for l in summary["links"]}
    dropped = sum(l[d]["dropped"] for l in links.values() for d in ("a_to_b", "b_to_a"))
    check(dropped > 0, "no frame dropped")
    # Retransmissions are in the pcap: some data fragment (frame ID 0x4f44)
    # from module 1 appears more than once on l1.
    rows = tshark(os.path.join(out, "ethernet.pcap"), "frame.interface_name", "eth.src", "data.data",
                  display_filter="eth.type == 0x4f44 && eth.src == %s" % MACS[1])
    on_l1 = [r[2] for r in rows if r[0] == "l1"]
    check(len(on_l1) > len(set(on_l1)), "no repeated data fragment on l1 in the pcap")
    # tshark's count and sizes per link equal summary.json's.
    rows = tshark(os.path.join(out, "ethernet.pcap"), "frame.interface_name", "frame.len")
    per = {}
    for name, length in rows:
        c = per.setdefault(name, [0, 0])
        c[0] += 1
        c[1] += int(length)
    for name, l in links.items():
        want = [l["a_to_b"]["captured_frames"] + l["b_to_a"]["captured_frames"],
                l["a_to_b"]["captured_bytes"] + l["b_to_a"]["captured_bytes"]]
        check(per.get(name, [0, 0]) == want,
              "link %s: tshark %s, summary %s" % (name, per.get(name), want))
        delivered = sum(l[d]["delivered"] + l[d]["corrupted"] for d in ("a_to_b", "b_to_a"))
        check(delivered == want[0], "link %s: %d arrived, %d captured" % (name, delivered, want[0]))
    check(summary["pcap"]["frames"] == len(rows), "pcap frames %s vs %d" % (summary["pcap"], len(rows)))


OUTPUTS = ["trace.json", "ethernet.pcap", "usage.csv", "console-m1.txt", "console-m2.txt",
           "console-m3.txt", "console-m4.txt"]


def same_outputs(a, b):
    return [f for f in OUTPUTS if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), False)]


def case_determinism(args):
    """The same seed twice: byte-identical; another seed: another loss pattern."""
    a, b, c = (os.path.join(args.work, "seed_" + x) for x in ("a", "b", "c"))
    image_run(args, a, seed=5, drop="0.02")
    image_run(args, b, seed=5, drop="0.02")
    differ = same_outputs(a, b)
    check(not differ, "same seed, different files: %s" % differ)
    image_run(args, c, seed=6, drop="0.02")
    check("ethernet.pcap" in same_outputs(a, c), "seeds 5 and 6 give the same pcap")
    drops = [[(l["name"], l["a_to_b"]["dropped"], l["b_to_a"]["dropped"])
              for l in load(x, "summary.json")["links"]] for x in (a, c)]
    check(drops[0] != drops[1], "seeds 5 and 6 drop the same frames: %s" % drops[0])


def case_sync_quantum(args):
    """Three synchronisation windows up to the lookahead: byte-identical outputs."""
    outs = []
    for q in ("auto", "2us", "700ns"):
        out = os.path.join(args.work, "quantum_" + q)
        run(args, out, os.path.join(args.configs, "organism4.yaml"), "--until", "0.3s",
            "--sync-quantum", q, "--set", "links.l1.drop=0.02")
        outs.append(out)
    for other in outs[1:]:
        differ = same_outputs(outs[0], other)
        check(not differ, "%s and %s differ in %s" % (outs[0], other, differ))
    s = load(outs[0], "summary.json")
    # auto: 1 ns below the lookahead (a 64-byte frame at 100 Mbit/s + 10 ns).
    check(abs(s["lookahead_seconds"] - 5.77e-6) < 1e-12 and
          abs(s["sync_quantum_seconds"] - 5.769e-6) < 1e-12, "auto window: %s" % s)
    # A window not below the lookahead is refused before anything runs.
    for q in ("10us", "5.77us"):
        p = run(args, os.path.join(args.work, "quantum_big"),
                os.path.join(args.configs, "organism4.yaml"), "--sync-quantum", q, expect=125)
        check("is not below the lookahead" in p.stderr, p.stderr)


def case_bad_config(args):
    """Malformed configurations fail with file:line:column before anything runs."""
    good = os.path.join(args.configs, "organism4.yaml")
    text = open(good).read()
    cases = [
        ("unknown_key", text.replace("    role: worker\n", "    rol: worker\n", 1),
         r":25:5: unknown key 'rol' in modules.2 \(did you mean 'role'\?\)"),
        ("wrong_type", text.replace("seed: 1", "seed: one"),
         r":14:9: organism.seed: expected a non-negative integer, not 'one'"),
        ("missing_firmware", text.replace("firmware: organism_node.elf", "firmware: gone.elf", 1),
         r":20:15: modules.1.firmware: firmware 'gone.elf' not found"),
        ("duplicate_mac", text.replace("3a:15:02:56:44:42", "3a:15:02:56:44:41"),
         r":24:5: modules.2.mac: MAC 3a:15:02:56:44:41 is already module 1's"),
        ("missing_module", text.replace("between: [4, switch.3]", "between: [9, switch.3]"),
         r":45:5: links.l4.between: there is no module 9 \(modules: 1, 2, 3, 4\)"),
    ]
    for name, body, pattern in cases:
        path = os.path.join(args.work, name + ".yaml")
        with open(path, "w") as f:
            f.write(body)
        out = os.path.join(args.work, "bad_" + name)
        p = run(args, out, path, "--firmware-dir", os.path.dirname(args.firmware), expect=125)
        check(re.search(re.escape(path) + pattern, p.stderr), "%s: stderr was:\n%s" % (name, p.stderr))
        check("nothing was simulated" in p.stderr, "%s: %s" % (name, p.stderr))
        check(not os.path.exists(out), "%s: outputs were written" % name)


def case_sigint(args):
    """SIGINT mid-run: exit 130 and complete, valid outputs."""
    out = os.path.join(args.work, "sigint")
    if os.path.exists(out):
        shutil.rmtree(out)
    cmd = [args.orgsim, "run", os.path.join(args.configs, "organism4.yaml"), "--until", "60s",
           "--out", out, "--quiet"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    # Interrupt once the run is under way: module 1 has sent its first image.
    while time.time() < deadline:
        c = os.path.join(out, "console-m1.txt")
        if os.path.exists(c) and "camera: sent frame=" in open(c).read():
            break
        if p.poll() is not None:
            break
        time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    check(p.returncode == 130, "exit %d after SIGINT: %s" % (p.returncode, err[-2000:]))
    summary = load(out, "summary.json")
    check(summary["end"] == "interrupted" and 0 < summary["simulated_seconds"] < 60, summary)
    trace = load(out, "trace.json")
    check(len(trace["traceEvents"]) > 100, "trace too short")
    rows = tshark(os.path.join(out, "ethernet.pcap"), "frame.len")
    check(len(rows) == summary["pcap"]["frames"] > 0, "pcap %d frames, summary %s" %
          (len(rows), summary["pcap"]))


def case_plot(args):
    """orgsim plot DIR draws the usage, memory and frame-rate PNGs."""
    out = os.path.join(args.work, "plot")
    run(args, out, os.path.join(args.configs, "organism4.yaml"), "--until", "0.5s")
    p = subprocess.run([args.orgsim, "plot", out, "--frame-marker", "image_sent"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    check(p.returncode == 0, "orgsim plot failed: %s" % p.stderr)
    for png in ("usage.png", "memory.png", "fps.png"):
        path = os.path.join(out, png)
        check(os.path.exists(path), "%s missing" % png)
        with open(path, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % png)


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orgsim", required=True)
    ap.add_argument("--configs", required=True, help="testbench/configs")
    ap.add_argument("--tests", required=True, help="tests/organism/configs")
    ap.add_argument("--firmware", required=True, help="organism_node.elf")
    ap.add_argument("--work", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    if args.case == "power_fault":
        args.configs = args.tests
    try:
        CASES[args.case](args)
    except Failure as e:
        print("FAIL %s: %s" % (args.case, e), file=sys.stderr)
        return 1
    print("ok %s" % args.case)
    return 0


if __name__ == "__main__":
    sys.exit(main())
