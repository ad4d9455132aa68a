#!/usr/bin/python3
"""What the lapping damage depends on: the reduced scene (a 75 um block lapped for 120 us, the
reference run's parameters) over several seeds, once per setting the thesis leaves open, and a
table of the cracks, broken bonds, c90 and roughness each setting leaves. Resumable: a run
whose results.json exists is not redone.

  /usr/bin/python3 examples/lapping/sensitivity.py --bin build/bin --work DIR [--seeds 4]
      [--calibration-ends FILE.json]

--calibration-ends: a granoo-calibrate calibration.json made with --bending-section 1 (its
failure_stress calibrated for the failure criterion read at the beams' ends); without it that
setting is left out. Writes DIR/sensitivity.md and DIR/sensitivity.json."""

import argparse
import json
import os
import statistics
import subprocess

# name, what it changes, block ("mid" or "ends"), extra options of granoo-lapping run
SETTINGS = [
    ("reference", "time-step ratio 0.5, rigid top wall, semi-free abrasives, bending moment "
     "read at mid-span", "mid", []),
    ("step-thesis", "time-step ratio 1/(2 pi), the thesis's k = 2 pi", "mid",
     ["--time-step-ratio", "0.159154943"]),
    ("step-0.8", "time-step ratio 0.8 (0.85 of the stability limit)", "mid",
     ["--time-step-ratio", "0.8"]),
    ("wall-per-element", "each top-wall element alone", "mid", ["--top-wall", "per-element"]),
    ("bound", "bound abrasives (grinding: Z held too)", "mid", ["--abrasive-mode", "bound"]),
    ("ends", "bending moment read at the beams' ends (BendingSection 1, its own sigma_mu_f)",
     "ends", []),
]
KEYS = ["cracks", "c90_likelihood", "rms", "rms_lines", "top_wall_drop", "peak_force"]


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--seeds", type=int, default=4)
    p.add_argument("--threads", default="2")
    p.add_argument("--calibration-ends")
    a = p.parse_args()
    lapping = os.path.join(a.bin, "granoo-lapping")
    os.makedirs(a.work, exist_ok=True)
    blocks = {"mid": os.path.join(a.work, "block-mid.gdd")}
    if a.calibration_ends:
        blocks["ends"] = os.path.join(a.work, "block-ends.gdd")
    for kind, path in blocks.items():
        if not os.path.exists(path):
            extra = ["--calibration", a.calibration_ends] if kind == "ends" else []
            run([lapping, "block", "--size", "75e-6", "--threads", a.threads, "--quiet",
                 "--out", path] + extra)
    table = {}
    for name, what, block, extra in SETTINGS:
        if block not in blocks:
            continue
        rows = []
        for seed in range(1, a.seeds + 1):
            out = os.path.join(a.work, name, f"seed{seed}")
            result = os.path.join(out, "results.json")
            if not os.path.exists(result):
                options = extra if "--time-step-ratio" in extra else \
                    ["--time-step-ratio", "0.5"] + extra
                run([lapping, "run", "--block", blocks[block], "--duration", "1.2e-4", "--seed",
                     str(seed), "--threads", a.threads, "--quiet", "--out", out] + options)
            r = json.load(open(result))
            rows.append({k: r.get(k) for k in KEYS} | {"broken": r["run"]["broken_bonds"]})
        table[name] = {"what": what, "seeds": rows}
    json.dump(table, open(os.path.join(a.work, "sensitivity.json"), "w"), indent=1)
    write_markdown(table, os.path.join(a.work, "sensitivity.md"))


def cell(rows, key, scale=1., digits=0):
    values = [r[key] * scale if r[key] is not None else None for r in rows]
    text = " ".join("–" if v is None else f"{v:.{digits}f}" for v in values)
    finite = [v for v in values if v is not None]
    mean = f"{statistics.mean(finite):.{digits + 1}f}" if finite else "–"
    return f"{mean} ({text})"


def write_markdown(table, path):
    lines = ["| Setting | What it changes | Cracks | Broken bonds | c90, max. likelihood (um) "
             "| rms (um) | rms, bare lines (um) | Top-wall drop (um) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, t in table.items():
        s = t["seeds"]
        lines.append(f"| {name} | {t['what']} | {cell(s, 'cracks')} | {cell(s, 'broken')} | "
                     f"{cell(s, 'c90_likelihood', 1e6, 1)} | {cell(s, 'rms', 1e6, 2)} | "
                     f"{cell(s, 'rms_lines', 1e6, 2)} | {cell(s, 'top_wall_drop', 1e6, 2)} |")
    lines.append("\nEach cell: the mean over the seeds, then every seed's value in order.")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
