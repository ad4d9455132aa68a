#!/usr/bin/python3
"""The bonded step and the cooker from 1,000 to 1,000,000 elements, for docs/performance.md:
cooks one cylinder per element count (`cooker cylinder --length 0.02 --radius
0.0025 --count N --seed 1`, two threads: the cooker's time and quality metrics), runs
`granoo-bench --sample` on each (the tension processing sequence; ns per element-step on one
and two threads, the bytes of the step's arrays) and writes DIR/scale.md, DIR/scale.json and
the plot DIR/scale.png. Run it alone: every figure is a wall time. Resumable: a cooked
sample and a finished benchmark are kept (DIR/samples/).

  /usr/bin/python3 scripts/bench-scale.py --bin build/bin --work DIR
      [--counts 1000,10000,100000,1000000] [--threads 1,2]"""

import argparse
import json
import os
import platform
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cmd, log):
    """Runs cmd under GNU time; returns its wall seconds and peak resident MB."""
    stats = log + ".time"
    with open(log, "w") as f:
        subprocess.run(["/usr/bin/time", "-f", "%e %M", "-o", stats] + cmd, check=True,
                       stdout=f, stderr=subprocess.STDOUT)
    seconds, kilobytes = open(stats).read().split()[-2:]
    return float(seconds), int(kilobytes) / 1024.


def cook(a, n):
    path = os.path.join(a.work, "samples", f"cyl-{n}.gdd")
    report = path[:-4] + ".json"
    if not os.path.exists(report):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        seconds, peak = timed([os.path.join(a.bin, "cooker"), "cylinder", "--length", "0.02",
                               "--radius", "0.0025", "--count", str(n), "--seed", "1",
                               "--threads", "2", "--json", "--out", path], path[:-4] + ".log")
        metrics = json.loads(re.search(r"^\{.*\}$", open(path[:-4] + ".log").read(),
                                       re.S | re.M).group(0))
        metrics.update(wall_seconds=seconds, peak_mb=peak)
        json.dump(metrics, open(report, "w"), indent=1)
    return path, json.load(open(report))


def bench(a, n, sample):
    log = os.path.join(a.work, "samples", f"bench-{n}.txt")
    if not os.path.exists(log + ".time"):
        steps = max(20, min(2000, 20_000_000 // n))
        timed([os.path.join(a.bin, "granoo-bench"), "--sample", sample, "--steps", str(steps),
               "--threads", a.threads], log)
    text = open(log).read()
    peak = float(open(log + ".time").read().split()[-1]) / 1024.
    threads = {int(t): float(ns) for t, ns in
               re.findall(r"threads (\d+):\s+([\d.]+) ns per element-step", text)}
    per_bond = {int(t): float(ns) for t, ns in
                re.findall(r"threads (\d+):.*?([\d.]+) ns per bond-step", text)}
    storage = re.search(r"storage: (\d+) bytes per element, (\d+) per bond", text)
    return {"ns_per_element_step": threads, "ns_per_bond_step": per_bond,
            "bytes_per_element": int(storage.group(1)), "bytes_per_bond": int(storage.group(2)),
            "peak_mb": peak}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--counts", default="1000,10000,100000,1000000")
    p.add_argument("--threads", default="1,2")
    a = p.parse_args()
    rows = []
    for n in [int(c) for c in a.counts.split(",")]:
        sample, metrics = cook(a, n)
        rows.append({"count": n, "cooker": metrics, "bench": bench(a, n, sample)})
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                            stdout=subprocess.PIPE, text=True).stdout.strip()
    cpu = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo")
                if line.startswith("model name")), platform.processor())
    report = {"commit": commit, "machine": f"{cpu}, {os.cpu_count()} cores", "rows": rows}
    json.dump(report, open(os.path.join(a.work, "scale.json"), "w"), indent=1)
    write_markdown(report, os.path.join(a.work, "scale.md"))
    plot(report, os.path.join(a.work, "scale.png"))


def write_markdown(report, path):
    threads = sorted({t for r in report["rows"] for t in r["bench"]["ns_per_element_step"]})
    head = ["elements", "bonds", "cooking (s, 2 threads)", "cooker peak (MB)", "coordination",
            "interior volume fraction", "dispersion", "anisotropy / noise"] + \
        [f"ns per element-step, {t} thread{'s' if t > 1 else ''}" for t in threads] + \
        ["speed-up", "bytes per element", "bytes per bond", "bench peak (MB)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in report["rows"]:
        c, b = r["cooker"], r["bench"]
        ns = b["ns_per_element_step"]
        speedup = ns[threads[0]] / ns[threads[-1]] if len(threads) > 1 else 1.
        cells = [f"{c['elements']:,}", f"{c['bonds']:,}", f"{c['wall_seconds']:.1f}",
                 f"{c['peak_mb']:.0f}", f"{c['coordination']:.3f}",
                 f"{c['interior_volume_fraction']:.4f}", f"{c['radius']['dispersion']:.4f}",
                 f"{c['anisotropy_ratio']:.2f}"] + [f"{ns[t]:.1f}" for t in threads] + \
            [f"{speedup:.2f}", str(b["bytes_per_element"]), str(b["bytes_per_bond"]),
             f"{b['peak_mb']:.0f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append(f"\nCommit {report['commit']}, {report['machine']}; "
                 "scripts/bench-scale.py (cooker cylinder L = 0.02 m, R = 0.0025 m, seed 1).")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def plot(report, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("bench-scale.py: no plot (matplotlib missing)")
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    counts = [r["cooker"]["elements"] for r in report["rows"]]
    threads = sorted({t for r in report["rows"] for t in r["bench"]["ns_per_element_step"]})
    for t in threads:
        ax.plot(counts, [r["bench"]["ns_per_element_step"][t] for r in report["rows"]], "o-",
                label=f"{t} thread{'s' if t > 1 else ''}")
    ax.axhline(60, color="k", ls="--", lw=0.8, label="target at 10,000, one thread (60 ns)")
    ax.set(xscale="log", xlabel="elements", ylabel="ns per element-step",
           title=f"Bonded step of a cooked cylinder ({report['commit']})")
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
