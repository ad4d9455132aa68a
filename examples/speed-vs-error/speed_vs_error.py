#!/usr/bin/python3
"""Speed against error of the tension test's E_M (thesis §3.4.1, §3.4.4-3.4.5), so that a
user can pick the cheapest setting for a given accuracy.

A. Element count: cylinders of the same size (0.02 x 0.0025 m), several seeds per count
   (fewer at the largest counts). For each sample E_M by the static solver (SolveStatic,
   examples/quasistatic/Static.inp: the converged answer of the protocol) and by dynamic
   relaxation (examples/tension/Tension.inp, --dynamic-iterations). Reported per count: the
   spread over the seeds (standard deviation / mean, and the largest deviation from the mean),
   the error of the mean against the converged value (the mean of the largest count), the
   error of the dynamic runs against the static answer of the same sample, and the wall time
   per run of each. A seed whose loaded face holds an unbonded element (SolveStatic refuses
   it) is replaced by the next one (skipped_seeds in results.json).
B. Dynamic-relaxation settings, on the first sample of --settings-count: E_M(n) from the
   free face's displacement every 100 iterations against the static E_M of the sample, for
   several time-step ratios (damping 0.9) and several damping coefficients (ratio 0.14): the
   iterations (and wall time) after which the error stays below 1% and 0.1%.

Writes OUT/results.json, OUT/speed_vs_error.png and OUT/report.md (the tables).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402

import numpy as np  # noqa: E402


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--counts", default="1000,2000,4000,8000,15000,30000")
    p.add_argument("--seeds", default="3,3,3,3,2,1", help="seeds per count")
    p.add_argument("--dynamic-iterations", type=int, default=14000)
    p.add_argument("--settings-count", type=int, default=2000, help="0: skip part B")
    p.add_argument("--settings-iterations", type=int, default=40000)
    p.add_argument("--ratios", default="0.14,0.3,0.6,1.0")
    p.add_argument("--dampings", default="0.5,0.7,0.8,0.9,0.95")
    p.add_argument("--out", default="Results-speed-vs-error")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    return p.parse_args()


def cylinder(out, n, seed, threads):
    sample = os.path.join(out, "samples", f"cylinder_{n}_s{seed}.gdd")
    gx.cook_cylinder(sample, 0.02, 0.0025, n, seed, threads)
    return sample


def dynamic(sample, out, micro, iterations, ratio, damping, threads):
    d = dict(gx.micro_defines(micro), sample=sample, iterations=iterations, ratio=ratio,
             damping=damping, force=1e-4 * 1e11 * math.pi * 0.0025 ** 2)
    results, wall = gx.granoo_run(gx.TENSION_INP, out, d, threads)
    return results, wall


def settle(iterations, errors, level):
    """First iteration after which |error| stays below level (nan if never)."""
    bad = np.nonzero(np.abs(errors) >= level)[0]
    if len(bad) == 0:
        return float(iterations[0])
    if bad[-1] + 1 >= len(iterations):
        return math.nan
    return float(iterations[bad[-1] + 1])


def main():
    a = parse()
    out = os.path.abspath(a.out)
    micro = gx.micro_parameters(a.micro)
    counts = [int(c) for c in a.counts.split(",")]
    seeds = [int(s) for s in a.seeds.split(",")]
    if len(seeds) != len(counts):
        sys.exit("error: --seeds needs one number per --counts entry")

    by_count = []
    for n, k in zip(counts, seeds):
        runs, skipped, seed = [], [], 0
        while len(runs) < k and seed < k + 6:
            seed += 1
            sample = cylinder(out, n, seed, a.threads)
            name = f"{n}_s{seed}"
            st = gx.elastic_properties_if_supported(sample, os.path.join(out, "static", name),
                                                    micro, a.threads)
            if st is None:
                skipped.append(seed)
                continue
            dy, dy_wall = dynamic(sample, os.path.join(out, "dynamic", name), micro,
                                  a.dynamic_iterations, 0.14, 0.9, a.threads)
            runs.append({"seed": seed, "static_young": st["young_modulus"],
                         "static_wall_s": st["wall_time_s"],
                         "dynamic_young": dy["young_modulus"], "dynamic_wall_s": dy_wall,
                         "dynamic_error": gx.relative_error(dy["young_modulus"],
                                                            st["young_modulus"])})
        e = np.array([r["static_young"] for r in runs])
        by_count.append({"count": n, "seeds": k, "runs": runs, "skipped_seeds": skipped, "young_mean": float(e.mean()),
                         "young_std": float(e.std(ddof=1)) / e.mean() if k > 1 else math.nan,
                         "young_max_deviation": float(np.max(np.abs(e - e.mean())) / e.mean()),
                         "static_wall_s": float(np.mean([r["static_wall_s"] for r in runs])),
                         "dynamic_wall_s": float(np.mean([r["dynamic_wall_s"] for r in runs])),
                         "dynamic_error": float(np.mean([abs(r["dynamic_error"])
                                                         for r in runs]))})
        print(f"N = {n:6d} x {k}: E_M {e.mean() / 1e9:.3f} GPa, spread (max dev) "
              f"{100 * by_count[-1]['young_max_deviation']:.2f} %, static "
              f"{by_count[-1]['static_wall_s']:.1f} s, dynamic ({a.dynamic_iterations} it) "
              f"{by_count[-1]['dynamic_wall_s']:.1f} s, error {100 * by_count[-1]['dynamic_error']:.2f} %")
    converged = by_count[-1]["young_mean"]
    for row in by_count:
        row["error_vs_converged"] = gx.relative_error(row["young_mean"], converged)

    # B. settings of the dynamic relaxation.
    settings, settings_young = [], math.nan
    if a.settings_count > 0:
        sample, st = settings_sample(out, a, counts, by_count, micro)
        settings_young = st["young_modulus"]
        settings = settings_runs(sample, st, out, a, micro)

    gx.write_json(os.path.join(out, "results.json"),
                  {"by_count": by_count, "converged_young": converged,
                   "settings_sample": {"count": a.settings_count,
                                       "static_young": settings_young},
                   "settings": settings, "micro_parameters": micro, "threads": a.threads})
    write_report(os.path.join(out, "report.md"), by_count, settings, a)
    plot(os.path.join(out, "speed_vs_error.png"), by_count, settings)
    return 0


def settings_sample(out, a, counts, by_count, micro):
    """The sample of part B (the first accepted seed of its count) and its static answer."""
    settings_seed = next(r["seed"] for row in by_count if row["count"] == a.settings_count
                         for r in row["runs"]) if a.settings_count in counts else 1
    sample = cylinder(out, a.settings_count, settings_seed, a.threads)
    st = gx.elastic_properties(sample, os.path.join(out, "static",
                                                    f"{a.settings_count}_s{settings_seed}"),
                               micro, a.threads)
    return sample, st


def settings_runs(sample, st, out, a, micro):
    """Part B: E_M(n) of dynamic relaxation runs against the static E_M, per setting."""
    settings = []
    combos = [(float(r), 0.9) for r in a.ratios.split(",")] + \
             [(0.14, float(c)) for c in a.dampings.split(",") if float(c) != 0.9]
    for ratio, damping in combos:
        run_dir = os.path.join(out, "settings", f"ratio{ratio}_damping{damping}")
        try:
            dy, wall = dynamic(sample, run_dir, micro, a.settings_iterations, ratio, damping,
                               a.threads)
        except SystemExit as failure:  # an unstable step: Check stops the run
            settings.append({"ratio": ratio, "damping": damping, "stable": False,
                             "message": str(failure)[-300:]})
            print(f"ratio {ratio} damping {damping}: unstable")
            continue
        s = gx.read_sensors(os.path.join(run_dir, "Sensors.txt"))
        it = s["Iteration[-]"]
        dL = s["xMax_DisplacementX[m]"]
        force = dy["force"]
        with np.errstate(divide="ignore", invalid="ignore"):
            young = force / (math.pi * st["R0"] ** 2) * st["L0"] / dL        # eq 3.11
        err = (young - st["young_modulus"]) / st["young_modulus"]
        ramp = it > 1000
        row = {"ratio": ratio, "damping": damping, "stable": True, "wall_s": wall,
               "iterations": a.settings_iterations,
               "final_error": float(err[-1]),
               "iterations_to_1pct": settle(it[ramp], err[ramp], 1e-2),
               "iterations_to_0.1pct": settle(it[ramp], err[ramp], 1e-3)}
        row["wall_to_1pct_s"] = wall * row["iterations_to_1pct"] / a.settings_iterations
        row["wall_to_0.1pct_s"] = wall * row["iterations_to_0.1pct"] / a.settings_iterations
        row["curve"] = {"iteration": it.tolist(), "error": err.tolist()}
        settings.append(row)
        print(f"ratio {ratio} damping {damping}: 1 % after {row['iterations_to_1pct']:.0f} it "
              f"({row['wall_to_1pct_s']:.1f} s), 0.1 % after {row['iterations_to_0.1pct']:.0f} it, "
              f"final {100 * row['final_error']:+.3f} %")

    return settings


def write_report(path, by_count, settings, a):
    lines = ["# Speed against error of the tension E_M", "",
             f"Threads: {a.threads}. Static: SolveStatic; dynamic: Tension.inp, "
             f"{a.dynamic_iterations} iterations, ratio 0.14, damping 0.9.", "",
             "| elements | seeds | E_M mean [GPa] | spread std [%] | max dev [%] | "
             "error vs converged [%] | static wall [s] | dynamic wall [s] | "
             "dynamic vs static [%] |", "|---|---|---|---|---|---|---|---|---|"]
    for r in by_count:
        lines.append(f"| {r['count']} | {r['seeds']} | {r['young_mean'] / 1e9:.3f} | "
                     f"{100 * r['young_std']:.2f} | {100 * r['young_max_deviation']:.2f} | "
                     f"{100 * r['error_vs_converged']:+.2f} | {r['static_wall_s']:.1f} | "
                     f"{r['dynamic_wall_s']:.1f} | {100 * r['dynamic_error']:.2f} |")
    if settings:
        lines += ["", f"Dynamic relaxation settings ({a.settings_count} elements):", "",
                  "| ratio | damping | iterations to 1 % | wall to 1 % [s] | iterations to 0.1 % | "
                  "wall to 0.1 % [s] | error at the end [%] |", "|---|---|---|---|---|---|---|"]
    for r in settings:
        if not r["stable"]:
            lines.append(f"| {r['ratio']} | {r['damping']} | unstable | | | | |")
            continue
        lines.append(f"| {r['ratio']} | {r['damping']} | {r['iterations_to_1pct']:.0f} | "
                     f"{r['wall_to_1pct_s']:.1f} | {r['iterations_to_0.1pct']:.0f} | "
                     f"{r['wall_to_0.1pct_s']:.1f} | {100 * r['final_error']:+.3f} |")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


def plot(path, by_count, settings):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.5))
    n = [r["count"] for r in by_count]
    ax = axes[0]
    ax.plot(n, [100 * r["young_max_deviation"] for r in by_count], "o-", label="spread (max dev)")
    ax.plot(n, [100 * abs(r["error_vs_converged"]) for r in by_count], "s-",
            label="|mean - converged|")
    ax.plot(n, [100 * r["dynamic_error"] for r in by_count], "^-",
            label="dynamic vs static")
    ax.set_xscale("log")
    ax.set_xlabel("elements")
    ax.set_ylabel("E_M error [%]")
    ax.legend(fontsize=8)
    ax = axes[1]
    ax.loglog(n, [r["static_wall_s"] for r in by_count], "o-", label="static (SolveStatic)")
    ax.loglog(n, [r["dynamic_wall_s"] for r in by_count], "s-", label="dynamic relaxation")
    ax.set_xlabel("elements")
    ax.set_ylabel("wall time per run [s]")
    ax.legend(fontsize=8)
    ax = axes[2]
    for r in settings:
        if r["stable"]:
            c = r["curve"]
            ax.semilogy(c["iteration"], np.abs(c["error"]) * 100,
                        label=f"ratio {r['ratio']}, damping {r['damping']}", lw=0.8)
    ax.set_xlabel("iteration")
    ax.set_ylabel("|E_M(n) - E_M static| [%]")
    ax.set_ylim(1e-3, 1e3)
    if settings:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
