#!/usr/bin/env python3
"""Reproduces thesis Figures 3.8 and 3.9 with the cooker (thesis §3.3.3-3.3.4).

Fig 3.8: the anisotropy e (eq 3.7) against the radius dispersion chi (0 to 0.4).
Fig 3.9: volume fraction, coordination and anisotropy against the number of elements
         (1,000 to 30,000) for a constant bounding volume of 1 m^3 (a 1 m cube).

Every sample is cooked by `cooker box --json`; the figures are written as PNG files and the
numbers as results.csv and results.md in the output folder.

    /usr/bin/python3 examples/cooker-study/study.py [--quick] [--method dynamic|growth]
        [--cooker build/bin/cooker] [--out cooker-study] [--seeds 1] [--threads T]

--quick: a smaller sweep (about a minute): chi in {0, 0.1, 0.25, 0.4} at 2,000 elements and
         N in {1,000, 2,000, 4,000}.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
KEYS = ["coordination", "volume_fraction", "interior_volume_fraction", "anisotropy",
        "anisotropy_noise", "anisotropy_ratio", "steps", "seconds"]


def find_cooker(given):
    candidates = [given] if given else [os.path.join(ROOT, d, "bin", "cooker")
                                        for d in ("build", "build-cook", "build-release")]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return c
    sys.exit("study.py: no cooker executable found (build it, or give --cooker PATH)")


def cook(cooker, count, chi, seed, method, threads, work):
    out = os.path.join(work, f"sample_{count}_{chi}_{seed}.gdd")
    command = [cooker, "box", "--size", "1", "1", "1", "--count", str(count), "--dispersion",
               str(chi), "--seed", str(seed), "--method", method, "--out", out, "--json"]
    if threads:
        command += ["--threads", str(threads)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"study.py: {' '.join(command)} failed:\n{result.stdout}{result.stderr}")
    os.remove(out)
    return json.loads(result.stdout)


def sweep(cooker, points, seeds, method, threads, work, label):
    rows = []
    for count, chi in points:
        runs = [cook(cooker, count, chi, seed, method, threads, work) for seed in range(1, seeds + 1)]
        row = {"study": label, "elements": count, "dispersion": chi, "seeds": seeds}
        for key in KEYS:
            values = [r[key] for r in runs]
            row[key] = statistics.mean(values)
            row[key + "_sd"] = statistics.stdev(values) if len(values) > 1 else 0.0
        rows.append(row)
        print(f"  N={count:6d} chi={chi:.2f}: coordination {row['coordination']:.3f}, "
              f"f {row['volume_fraction']:.4f} (interior {row['interior_volume_fraction']:.4f}), "
              f"e {row['anisotropy']:.3e} = {row['anisotropy_ratio']:.2f} e_noise, "
              f"{row['steps']:.0f} steps, {row['seconds']:.1f} s", flush=True)
    return rows


def plot_dispersion(rows, path):
    chi = [r["dispersion"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.errorbar(chi, [r["anisotropy"] for r in rows], yerr=[r["anisotropy_sd"] for r in rows],
                marker="o", label="e (eq 3.7)")
    ax.plot(chi, [r["anisotropy_noise"] for r in rows], "k--", label="e_noise (random directions)")
    ax.set_xlabel("radius dispersion chi = (Rmax - Rmin) / mean R")
    ax.set_ylabel("anisotropy e")
    ax.set_yscale("log")
    ax.set_title(f"Fig 3.8: anisotropy against dispersion (N = {rows[0]['elements']})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_count(rows, path):
    n = [r["elements"] for r in rows]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    axes[0].plot(n, [r["volume_fraction"] for r in rows], "o-", label="over the equivalent box")
    axes[0].plot(n, [r["interior_volume_fraction"] for r in rows], "s-", label="interior")
    axes[0].axhspan(0.62, 0.66, color="g", alpha=0.1)
    axes[0].set_ylabel("volume fraction f")
    axes[0].legend()
    axes[1].plot(n, [r["coordination"] for r in rows], "o-")
    axes[1].axhspan(5.9, 6.5, color="g", alpha=0.1)
    axes[1].set_ylabel("coordination number")
    axes[2].plot(n, [r["anisotropy"] for r in rows], "o-", label="e")
    axes[2].plot(n, [r["anisotropy_noise"] for r in rows], "k--", label="e_noise")
    axes[2].set_yscale("log")
    axes[2].set_ylabel("anisotropy e")
    axes[2].legend()
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("number of elements (1 m^3 cube)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"Fig 3.9: convergence with the number of elements (chi = {rows[0]['dispersion']})")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_tables(rows, folder):
    fields = ["study", "elements", "dispersion", "seeds"] + [k for key in KEYS for k in (key, key + "_sd")]
    with open(os.path.join(folder, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    with open(os.path.join(folder, "results.md"), "w") as f:
        f.write("| study | N | chi | coordination | f | f interior | e | e_noise | e/e_noise | steps | s |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['study']} | {r['elements']} | {r['dispersion']:.2f} | {r['coordination']:.3f} | "
                    f"{r['volume_fraction']:.4f} | {r['interior_volume_fraction']:.4f} | "
                    f"{r['anisotropy']:.3e} | {r['anisotropy_noise']:.3e} | {r['anisotropy_ratio']:.2f} | "
                    f"{r['steps']:.0f} | {r['seconds']:.1f} |\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="a smaller sweep (about a minute)")
    parser.add_argument("--method", default="dynamic", choices=["dynamic", "growth"])
    parser.add_argument("--cooker", help="the cooker executable (default: build*/bin/cooker)")
    parser.add_argument("--out", default="cooker-study", help="output folder (default cooker-study)")
    parser.add_argument("--seeds", type=int, default=1, help="samples per point, averaged")
    parser.add_argument("--threads", type=int, help="cooker --threads")
    args = parser.parse_args()
    cooker = find_cooker(args.cooker)
    os.makedirs(args.out, exist_ok=True)
    if args.quick:
        dispersion = [(2000, chi) for chi in (0.0, 0.1, 0.25, 0.4)]
        counts = [(n, 0.25) for n in (1000, 2000, 4000)]
    else:
        dispersion = [(10000, chi) for chi in (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4)]
        counts = [(n, 0.25) for n in (1000, 2000, 5000, 10000, 20000, 30000)]
    with tempfile.TemporaryDirectory() as work:
        print(f"Fig 3.8: anisotropy against dispersion ({args.method})", flush=True)
        rows38 = sweep(cooker, dispersion, args.seeds, args.method, args.threads, work, "fig3.8")
        print(f"Fig 3.9: convergence with the element count ({args.method})", flush=True)
        rows39 = sweep(cooker, counts, args.seeds, args.method, args.threads, work, "fig3.9")
    plot_dispersion(rows38, os.path.join(args.out, "fig3_8_anisotropy_dispersion.png"))
    plot_count(rows39, os.path.join(args.out, "fig3_9_convergence.png"))
    write_tables(rows38 + rows39, args.out)
    print(f"written: {args.out}/fig3_8_anisotropy_dispersion.png, fig3_9_convergence.png, "
          f"results.csv, results.md")


if __name__ == "__main__":
    main()
