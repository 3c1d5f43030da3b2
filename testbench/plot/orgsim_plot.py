#!/usr/bin/python3
"""Plots of an organism run: `orgsim plot DIR` (testbench/cli/plot.cc).

usage.png   processor usage per module over time (thesis Fig. 8.9)
memory.png  free heap per module over time (Figs. 8.10 and 8.21)
fps.png     frames per second from the firmware's frame markers (Fig. 8.11),
            only when the trace has such markers
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    print("orgsim plot: " + message, file=sys.stderr)
    sys.exit(2)


def read_usage(path):
    series = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            m = series.setdefault(row["module"], {"t": [], "usage": [], "free": []})
            m["t"].append(float(row["time_s"]))
            m["usage"].append(float(row["usage_percent"]))
            free = row.get("heap_free", "")
            m["free"].append(float(free) / 1024 if free else float("nan"))
    return series


def frame_times(trace_path, marker):
    with open(trace_path) as f:
        events = json.load(f)["traceEvents"]
    names = {}
    times = {}
    for e in events:
        if e.get("ph") == "M" and e.get("name") == "process_name":
            names[e["pid"]] = e["args"]["name"]
        if e.get("ph") == "i" and e.get("name") == marker:
            times.setdefault(e["pid"], []).append(float(e["ts"]) / 1e6)
    return names, times


def main(argv):
    if not argv:
        fail("usage: orgsim plot DIR [--frame-marker NAME]")
    out = argv[0]
    marker = "frame_done"
    if len(argv) >= 3 and argv[1] == "--frame-marker":
        marker = argv[2]
    elif len(argv) > 1:
        fail("unknown arguments: " + " ".join(argv[1:]))
    usage_csv = os.path.join(out, "usage.csv")
    if not os.path.exists(usage_csv):
        fail(usage_csv + " not found (run `orgsim run CONFIG.yaml --out DIR` first)")
    series = read_usage(usage_csv)
    if not series:
        fail(usage_csv + " has no samples")
    written = []

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for module, s in sorted(series.items(), key=lambda kv: int(kv[0])):
        ax.plot(s["t"], s["usage"], label="module " + module)
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("processor usage (%)")
    ax.set_ylim(0, 105)
    ax.set_title("Processor usage per module")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "usage.png"), dpi=100, metadata={"Software": None})
    plt.close(fig)
    written.append("usage.png")

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for module, s in sorted(series.items(), key=lambda kv: int(kv[0])):
        ax.plot(s["t"], s["free"], label="module " + module)
    ax.set_xlabel("simulated time (s)")
    ax.set_ylabel("free heap (KiB)")
    ax.set_title("Free memory per module (newlib heap)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "memory.png"), dpi=100, metadata={"Software": None})
    plt.close(fig)
    written.append("memory.png")

    trace = os.path.join(out, "trace.json")
    if os.path.exists(trace):
        names, times = frame_times(trace, marker)
        if times:
            fig, ax = plt.subplots(figsize=(8, 4.5))
            for pid, ts in sorted(times.items()):
                ts.sort()
                fps = [1.0 / (b - a) if b > a else 0.0 for a, b in zip(ts, ts[1:])]
                ax.plot(ts[1:], fps, marker="o", label=names.get(pid, str(pid)))
            ax.set_xlabel("simulated time (s)")
            ax.set_ylabel("frames per second")
            ax.set_title("Frame rate (markers '%s')" % marker)
            ax.grid(True, alpha=0.3)
            ax.legend()
            fig.tight_layout()
            fig.savefig(os.path.join(out, "fps.png"), dpi=100, metadata={"Software": None})
            plt.close(fig)
            written.append("fps.png")
    print("orgsim plot: wrote " + ", ".join(os.path.join(out, w) for w in written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
