#!/usr/bin/python3
"""The convergence of the lapping reference run (thesis Table 4.8, "référence": 1.6 kg, 15 rpm,
7 abrasives of 10 um, 1 ms) in its numerical settings: the time-step ratio (0.5 and the
thesis's k = 2 pi, against the campaign's 0.8), the block's width along X and Z (300 um against
150 um) and its element size (a mean radius of 3.5 um against 4.7 um). The reference is the
campaign's own (DIR/reference/seed<S> of `granoo-lapping campaign`, its seeds' spread the
yardstick); each setting changes one thing and runs the same seeds, one thread per run, one
run at a time (the campaign may run beside it). Resumable: a run whose results.json exists is
not redone, a stopped or killed one continues from its checkpoint.

  /usr/bin/python3 examples/lapping/convergence.py --bin build/bin --campaign DIR \\
      --block block.gdd --calibration calibration.json --work WORK [--seeds 1,2]
      [--only NAME,...]

--block: the campaign's block; --calibration: the calibration it was cooked with (the other
blocks are cooked with it). Writes WORK/convergence.md and WORK/convergence.json: for each
setting the maximum-likelihood c90, the cracks, the roughness and the cost, and whether the
mean c90 lies within the campaign reference's spread (one standard deviation over its seeds)."""

import argparse
import glob
import json
import os
import statistics
import subprocess

# name, what it changes, block, run options beyond the reference's (abrasives: the same
# coverage as the campaign's 7 on 150 um x 150 um).
SETTINGS = [
    ("step-0.5", "time-step ratio 0.5 (0.53 of the stability limit)", "block",
     ["--time-step-ratio", "0.5", "--abrasives", "7"]),
    ("wide", "block 300 um along X and Z (4 times the lapped area, 28 abrasives)", "wide",
     ["--time-step-ratio", "0.8", "--abrasives", "28"]),
    ("fine", "mean element radius 3.5 um (2.4 times the elements)", "fine",
     ["--time-step-ratio", "0.8", "--abrasives", "7"]),
    ("step-thesis", "time-step ratio 1/(2 pi), the thesis's k = 2 pi (0.17 of the limit)",
     "block", ["--time-step-ratio", "0.159154943", "--abrasives", "7"]),
]
BLOCKS = {"wide": ["--width", "300e-6"], "fine": ["--radius", "3.5e-6"]}
REFERENCE = ["--preload-kg", "1.6", "--tool-rpm", "15", "--abrasive-radius", "10e-6",
             "--duration", "1e-3"]
KEYS = ["cracks", "c90_likelihood", "c90_empirical", "rms", "rms_lines", "elements", "steps",
        "seconds", "ns_per_element_step"]


def run(cmd, log):
    os.makedirs(os.path.dirname(log), exist_ok=True)
    with open(log, "a") as f:
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT)


def row(path):
    r = json.load(open(path))
    return {k: r.get(k) for k in KEYS} | {"broken": r["run"]["broken_bonds"]}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", required=True)
    p.add_argument("--campaign", required=True)
    p.add_argument("--block", required=True)
    p.add_argument("--calibration", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--seeds", default="1,2")
    p.add_argument("--only", default="")
    a = p.parse_args()
    lapping = os.path.join(a.bin, "granoo-lapping")
    os.makedirs(a.work, exist_ok=True)
    seeds = [int(s) for s in a.seeds.split(",")]
    only = set(filter(None, a.only.split(",")))
    blocks = {"block": a.block}
    settings = [t for t in SETTINGS if not only or t[0] in only]
    for _, _, block, _ in settings:
        if block not in blocks:
            blocks[block] = os.path.join(a.work, f"block-{block}.gdd")
            if not os.path.exists(blocks[block]):
                run([lapping, "block", "--calibration", a.calibration, "--threads", "1",
                     "--quiet", "--out", blocks[block]] + BLOCKS[block], blocks[block] + ".log")
    # The first seed of every setting before the second of any: a stopped study has the most
    # settings to show.
    for seed in seeds:
        for name, _, block, extra in settings:
            out = os.path.join(a.work, name, f"seed{seed}")
            if os.path.exists(os.path.join(out, "results.json")):
                continue
            restart = ["--restart"] if os.path.exists(os.path.join(out, "checkpoint.gdd")) else []
            run([lapping, "run", "--block", blocks[block], "--seed", str(seed), "--threads", "1",
                 "--checkpoint-every", "200000", "--quiet", "--out", out] + REFERENCE + extra +
                restart, out + ".log")
    table = {name: {"what": what, "seeds": [row(os.path.join(a.work, name, f"seed{seed}",
                                                             "results.json")) for seed in seeds]}
             for name, what, _, _ in settings}
    reference = [row(f) for f in sorted(glob.glob(os.path.join(a.campaign, "reference", "seed*",
                                                               "results.json")))]
    json.dump({"reference": reference, "settings": table},
              open(os.path.join(a.work, "convergence.json"), "w"), indent=1)
    write_markdown(reference, table, os.path.join(a.work, "convergence.md"))


def spread(rows, key, scale=1.):
    v = [r[key] * scale for r in rows if r[key] is not None]
    if not v:
        return None, None
    return statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else 0.)


def cell(rows, key, scale=1., digits=1):
    m, s = spread(rows, key, scale)
    if m is None:
        return "–"
    each = " ".join("–" if r[key] is None else f"{r[key] * scale:.{digits}f}" for r in rows)
    return f"{m:.{digits}f} ± {s:.{digits}f} ({each})"


def write_markdown(reference, table, path):
    ref_mean, ref_spread = spread(reference, "c90_likelihood", 1e6)
    lines = ["| Setting | What it changes | Seeds | c90, max. likelihood (um) | within the "
             "reference's spread | cracks | broken beams | rms, bare lines (um) | elements | "
             "steps | wall time (s) | ns per element-step |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def line(name, what, rows):
        m, _ = spread(rows, "c90_likelihood", 1e6)
        within = "–" if m is None or ref_mean is None or name == "reference" else \
            ("yes" if abs(m - ref_mean) <= ref_spread else "no") + f" ({m - ref_mean:+.1f})"
        lines.append(f"| {name} | {what} | {len(rows)} | {cell(rows, 'c90_likelihood', 1e6)} | "
                     f"{within} | {cell(rows, 'cracks', 1., 0)} | {cell(rows, 'broken', 1., 0)} | "
                     f"{cell(rows, 'rms_lines', 1e6, 2)} | {rows[0]['elements']} | "
                     f"{rows[0]['steps']} | {cell(rows, 'seconds', 1., 0)} | "
                     f"{cell(rows, 'ns_per_element_step', 1., 0)} |")
    if reference:
        line("reference", "the campaign's: ratio 0.8, 150 um block, 4.7 um elements", reference)
    for name, t in table.items():
        line(name, t["what"], t["seeds"])
    lines.append("\nEach cell: the mean ± the standard deviation over the seeds, then every "
                 "seed's value in order. Within the reference's spread: the setting's mean c90 "
                 "differs from the campaign reference's mean by at most one standard deviation "
                 "of the reference's seeds (the difference in um).")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
