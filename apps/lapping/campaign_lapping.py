#!/usr/bin/python3
"""The tables and figures of a granoo-lapping campaign (thesis Tables 4.9-4.10, Figs 4.22,
4.23, 4.25, 4.27): python3 campaign_lapping.py DIR reads DIR/<run>/seed<S>/results.json and
Damage.txt and writes DIR/table.md, DIR/trends.md, DIR/campaign.json and, with matplotlib,
DIR/c90_runs.png, DIR/c90_time_<series>.png and DIR/c90_rms.png. Lengths in um."""
import csv
import glob
import json
import math
import os
import statistics
import sys

UM = 1e6
# The window of the stabilised c90: the last 30 % of the run (LappingAnalysis::StableFraction).
STABLE_FRACTION = 0.3
# Table 4.8 in order, with the thesis's Table 4.9 (c90 um, rms um, ratio).
RUNS = [("reference", "référence", 17, 10.8, 1.6), ("pressure-minus", "pression -", 18, 10.2, 1.8),
        ("pressure-plus", "pression +", 19, 10.5, 1.8), ("speed-minus", "vitesse -", 12, 9.0, 1.3),
        ("speed-plus", "vitesse +", 18, 9.5, 1.9), ("radius-minus", "rayon -", 11, 8.0, 1.4),
        ("radius-plus", "rayon +", 22, 13.0, 1.7),
        ("concentration-plus", "concentration +", 14, 8.4, 1.7),
        ("concentration-plus-plus", "concentration ++", 13, 9.5, 1.4)]
# Table 4.10: the parameter increasing along the series; the thesis's experimental and
# numerical arrows (+1 increasing c90, -1 decreasing, 0 unknown; GAP-24).
SERIES = [("rotation speed", ["speed-minus", "reference", "speed-plus"], -1, +1, "Fig 4.23"),
          ("pressure", ["pressure-minus", "reference", "pressure-plus"], -1, 0, "Fig 4.22"),
          ("concentration", ["reference", "concentration-plus", "concentration-plus-plus"], +1, -1,
           "Fig 4.27"),
          ("abrasive size", ["radius-minus", "reference", "radius-plus"], +1, +1, "Fig 4.25")]
ARROW = {1: "↗", -1: "↘", 0: "?"}


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f, delimiter="\t"))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def stats(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return None, None, 0
    return statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else 0.), len(v)


def fmt(values, scale=1., digits=1):
    m, s, n = stats(values)
    if m is None:
        return "–"
    return f"{m * scale:.{digits}f} ± {s * scale:.{digits}f}"


def at(series_t, series_y, t):
    """y at time t, linear between the finite samples, the last one up to a sampling interval
    past it (a run's end falls between two measurements); None outside."""
    pts = [(a, b) for a, b in zip(series_t, series_y) if math.isfinite(b)]
    for (t0, y0), (t1, y1) in zip(pts, pts[1:]):
        if t0 <= t <= t1:
            return y0 + (y1 - y0) * (t - t0) / (t1 - t0) if t1 > t0 else y0
    if len(pts) > 1 and 0. <= t - pts[-1][0] <= pts[-1][0] - pts[-2][0]:
        return pts[-1][1]
    return None


def stabilised(damage, column):
    """The mean of a Damage.txt column over the last STABLE_FRACTION of the run."""
    t = damage["Time[s]"]
    start = t[-1] * (1. - STABLE_FRACTION)
    v = [y for x, y in zip(t, damage[column]) if x >= start and math.isfinite(y)]
    return statistics.mean(v) if v else None


def load(d):
    runs = {}
    for name, *_ in RUNS:
        seeds = []
        for path in sorted(glob.glob(os.path.join(d, name, "seed*", "results.json"))):
            r = json.load(open(path))
            r["seed"] = int(os.path.basename(os.path.dirname(path))[4:])
            r["damage"] = table(os.path.join(os.path.dirname(path), "Damage.txt"))
            # The tables lead with the maximum-likelihood c90 (docs/decisions.md, "Lapping
            # post-processing"), stabilised as the least-squares one is.
            r["c90_ml"] = stabilised(r["damage"], "C90Likelihood[m]")
            seeds.append(r)
        if seeds:
            runs[name] = sorted(seeds, key=lambda r: r["seed"])
    return runs


def ratio(r, key="rms"):
    return r["c90_ml"] / r[key] if r["c90_ml"] and r.get(key) else None


def main(d):
    runs = load(d)
    lines = ["| Run | Thesis | Seeds | c90 (um) | thesis | cracks | c90, least squares (um) "
             "| R² of the fit | rms (um) | rms, bare lines (um) | thesis | c90/rms "
             "| c90/rms, lines | thesis | wall time (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    ratios, ratiosLines = [], []
    for name, thesis, c90, rms, rat in RUNS:
        rs = runs.get(name, [])
        if not rs:
            continue
        ratios += [ratio(r) for r in rs if ratio(r)]
        ratiosLines += [ratio(r, "rms_lines") for r in rs if ratio(r, "rms_lines")]
        lines.append(f"| {name} | {thesis} | {len(rs)} | {fmt([r['c90_ml'] for r in rs], UM)} | "
                     f"{c90} | {fmt([r['cracks'] for r in rs], 1., 0)} | "
                     f"{fmt([r['c90'] for r in rs], UM)} | "
                     f"{fmt([r['r_squared'] for r in rs], 1., 2)} | "
                     f"{fmt([r['rms'] for r in rs], UM, 2)} | "
                     f"{fmt([r.get('rms_lines') for r in rs], UM, 2)} | {rms} | "
                     f"{fmt([ratio(r) for r in rs], 1., 2)} | "
                     f"{fmt([ratio(r, 'rms_lines') for r in rs], 1., 2)} | {rat} | "
                     f"{fmt([r['seconds'] for r in rs], 1., 0)} |")
    m, s, n = stats(ratios)
    if m is not None:
        ml, sl, nl = stats(ratiosLines)
        lines.append(f"\nc90/rms over every run and seed: {m:.2f} ± {s:.2f} ({n} runs); with the "
                     f"rms of the bare lines: " + (f"{ml:.2f} ± {sl:.2f}" if ml else "–") +
                     " (thesis 1.6 ± 0.2). Each cell: mean ± standard deviation over the seeds; "
                     "c90 is ln 10 / b with the maximum-likelihood decay b = 1 / mean depth, "
                     "stabilised (its mean over the last 30 % of the run), the least-squares "
                     "fit of the 2.5 um histogram and its R² beside it; the rms is read by a probe ball of the elements' mean radius, the bare lines' "
                     "by the thesis's lines (the lowest element each vertical line meets).")
    with open(os.path.join(d, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    trends = ["| Parameter (increasing) | Runs | Experiment | Thesis model | Ours (means) | "
              "Seeds with c90 increasing / decreasing / neither |", "|---|---|---|---|---|---|"]
    for label, names, exp, num, fig in SERIES:
        if not all(n in runs for n in names):
            continue
        means = [stats([r["c90_ml"] for r in runs[n]])[0] for n in names]
        seeds = sorted(set.intersection(*[{r["seed"] for r in runs[n]} for n in names]))
        up = down = other = 0
        for sd in seeds:
            v = [next(r["c90_ml"] for r in runs[n] if r["seed"] == sd) for n in names]
            if all(v) and v[0] < v[1] < v[2]:
                up += 1
            elif all(v) and v[0] > v[1] > v[2]:
                down += 1
            else:
                other += 1
        ours = (1 if means[0] < means[1] < means[2] else -1 if means[0] > means[1] > means[2] else 0) \
            if all(x is not None for x in means) else 0
        trends.append(f"| {label} | {' → '.join(names)} | {ARROW[exp]} | {ARROW[num]} | "
                      f"{ARROW[ours]} ({', '.join('%.1f' % (x * UM) if x else '–' for x in means)} um)"
                      f" | {up} / {down} / {other} |")
    # Equal sliding distance (thesis §4.4.4: "vitesse -" ran 2.5 ms to slide as far).
    speed = [n for n in ("speed-minus", "reference", "speed-plus") if n in runs]
    if speed:
        distance = min(r["parameters"]["tool_speed"] * r["parameters"]["duration"]
                       for n in speed for r in runs[n])
        trends.append(f"\nAt an equal sliding distance of {distance * UM:.0f} um (c90 of each run "
                      "when the tool has slid that far, mean ± spread over the seeds):")
        for n in speed:
            vals = [at(r["damage"]["Time[s]"], r["damage"]["C90Likelihood[m]"],
                       distance / r["parameters"]["tool_speed"]) for r in runs[n]]
            trends.append(f"- {n} ({runs[n][0]['parameters']['tool_speed']:.3g} m/s): "
                          f"{fmt(vals, UM)} um")
    with open(os.path.join(d, "trends.md"), "w") as f:
        f.write("\n".join(trends) + "\n")
    summary = {n: [{k: r[k] for k in ("seed", "c90_ml", "c90", "c90_likelihood", "decay", "amplitude",
                                      "r_squared", "cracks", "rms", "pv", "peak_force",
                                      "preload_force", "top_wall_drop", "quiet_peak_duration",
                                      "quiet_peak_travel_over_radius", "seconds")}
                   for r in rs] for n, rs in runs.items()}
    with open(os.path.join(d, "campaign.json"), "w") as f:
        json.dump(summary, f, indent=1)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("campaign_lapping.py: no figures (matplotlib missing)")
        return
    fig, ax = plt.subplots(figsize=(8, 4))
    present = [n for n, *_ in RUNS if n in runs]
    for k, n in enumerate(present):
        vals = [r["c90_ml"] * UM for r in runs[n] if r["c90_ml"]]
        ax.plot([k] * len(vals), vals, "o", color="C0", alpha=0.5)
        m, s, _ = stats(vals)
        if m is not None:
            ax.errorbar(k + 0.15, m, yerr=s, fmt="s", color="C0")
        ax.plot(k - 0.15, next(c for nn, _, c, *_ in RUNS if nn == n), "*", color="C3", ms=10)
    ax.set_xticks(range(len(present)))
    ax.set_xticklabels(present, rotation=30, ha="right", fontsize=8)
    ax.set(ylabel="c90 [um]", title="c90 of each run: seeds (dots), mean ± spread, thesis (star)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "c90_runs.png"), dpi=110)
    plt.close(fig)
    for label, series, exp, num, figname in SERIES:
        if not any(n in runs for n in series):
            continue
        fig, ax = plt.subplots(figsize=(6, 3.5))
        for k, n in enumerate(x for x in series if x in runs):
            for j, r in enumerate(runs[n]):
                ax.plot([t * 1e6 for t in r["damage"]["Time[s]"]],
                        [c * UM for c in r["damage"]["C90Likelihood[m]"]], color=f"C{k}",
                        alpha=0.6,
                        label=n if j == 0 else None)
        ax.set(xlabel="time [us]", ylabel="c90 [um]", title=f"c90 against time, {label} ({figname})")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "c90_time_" + label.replace(" ", "_") + ".png"), dpi=110)
        plt.close(fig)
    fig, ax = plt.subplots(figsize=(5, 4))
    for k, n in enumerate(present):
        ax.plot([r["rms"] * UM for r in runs[n]], [r["c90_ml"] * UM if r["c90_ml"] else math.nan
                                                   for r in runs[n]], "o", color=f"C{k % 10}", label=n)
    xs = [0, max(r["rms"] * UM for rs in runs.values() for r in rs) * 1.1]
    ax.plot(xs, [1.6 * x for x in xs], "k--", label="c90 = 1.6 rms (thesis)")
    ax.set(xlabel="rms roughness [um]", ylabel="c90 [um]", title="SSD against roughness")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "c90_rms.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
