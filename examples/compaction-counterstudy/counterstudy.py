#!/usr/bin/python3
"""The "badly compacted" counter-study of thesis §3.6.6 (Fig 3.29): the mesh
convergence study of thesis §3.4.5 (E_M and nu_M of cylinders of the same size and growing element
counts, several samples per count, the same micro parameters) on well-compacted samples and
on samples whose compaction stopped as soon as the coordination reached 5.

Families (cooker cylinder, the same length and radius):
  well   the standard compaction (cooker default: dynamic, stabilised, coordination ~5.8-6);
  growth the radius-growth compaction run to its end (same method as "bad", fully compacted);
  bad    --method growth --target-coordination 5: stopped at coordination 5, not stabilised.
A seed whose loaded face holds an unbonded element (SolveStatic refuses it) is replaced by
the next one (listed in results.json as skipped_seeds). E_M and nu_M come from the static
tension test (examples/quasistatic/Static.inp, SolveStatic;
eqs 3.8-3.12). The spread of a count is the largest deviation from the mean of its seeds,
relative to that mean (the thesis's "within 3% of the mean" figure).

Writes OUT/results.json and OUT/counterstudy.png. --check exits 1 unless, at the largest
count, the bad family's E_M spread is larger than the well family's.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402

import numpy as np  # noqa: E402

FAMILIES = {"well": [], "growth": ["--method", "growth"],
            "bad": ["--method", "growth", "--target-coordination", 5]}


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--counts", default="500,1000,2000,4000")
    p.add_argument("--seeds", type=int, default=4)
    p.add_argument("--length", type=float, default=0.02)
    p.add_argument("--radius", type=float, default=0.0025)
    p.add_argument("--families", default="well,growth,bad")
    p.add_argument("--out", default="Results-counterstudy")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--check", action="store_true")
    return p.parse_args()


def spread(values):
    v = np.asarray(values)
    return float(np.max(np.abs(v - v.mean())) / abs(v.mean()))


def main():
    a = parse()
    out = os.path.abspath(a.out)
    micro = gx.micro_parameters(a.micro)
    counts = [int(c) for c in a.counts.split(",")]
    families = [f for f in a.families.split(",") if f]
    if set(families) - set(FAMILIES) or "well" not in families or "bad" not in families:
        sys.exit(f"error: --families takes well and bad (required) and growth, not {a.families}")
    table = {}
    for family in families:
        table[family] = []
        for n in counts:
            runs, skipped, seed = [], [], 0
            while len(runs) < a.seeds and seed < a.seeds + 6:
                seed += 1
                name = f"{family}_{n}_s{seed}"
                sample = os.path.join(out, "samples", name + ".gdd")
                metrics = gx.cook("cylinder", sample,
                                  ["--length", a.length, "--radius", a.radius, "--count", n,
                                   "--seed", seed] + FAMILIES[family], a.threads)
                r = gx.elastic_properties_if_supported(sample, os.path.join(out, "tension", name),
                                                       micro, a.threads)
                if r is None:
                    skipped.append(seed)
                    continue
                runs.append({"seed": seed, "young_modulus": r["young_modulus"],
                             "poisson_ratio": r["poisson_ratio"],
                             "coordination": metrics["coordination"],
                             "volume_fraction": metrics["volume_fraction"]})
            e = [r["young_modulus"] for r in runs]
            nu = [r["poisson_ratio"] for r in runs]
            row = {"count": n, "runs": runs, "skipped_seeds": skipped, "young_mean": float(np.mean(e)),
                   "poisson_mean": float(np.mean(nu)), "young_spread": spread(e),
                   "poisson_spread": spread(nu),
                   "coordination_mean": float(np.mean([r["coordination"] for r in runs]))}
            table[family].append(row)
            print(f"{family:6s} N = {n:6d}: coordination {row['coordination_mean']:.2f}, "
                  f"E_M {row['young_mean'] / 1e9:.2f} GPa +- {100 * row['young_spread']:.2f} %, "
                  f"nu_M {row['poisson_mean']:.4f} +- {100 * row['poisson_spread']:.2f} %")
    ok = table["bad"][-1]["young_spread"] > table["well"][-1]["young_spread"]
    gx.write_json(os.path.join(out, "results.json"),
                  {"families": table, "micro_parameters": micro, "seeds": a.seeds,
                   "bad_spread_larger_at_largest_count": ok})

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for family in families:
        rows = table[family]
        n = [r["count"] for r in rows]
        axes[0].plot(n, [100 * r["young_spread"] for r in rows], "o-", label=family)
        axes[1].plot(n, [100 * r["poisson_spread"] for r in rows], "o-", label=family)
        for r in rows:
            axes[2].plot([r["count"]] * len(r["runs"]),
                         [x["young_modulus"] / 1e9 for x in r["runs"]], "o",
                         color={"well": "C0", "growth": "C1", "bad": "C2"}[family], ms=3)
    axes[0].set_ylabel("E_M: largest deviation from the mean [%]")
    axes[1].set_ylabel("nu_M: largest deviation from the mean [%]")
    axes[2].set_ylabel("E_M of each sample [GPa]")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("elements")
    axes[0].legend()
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "counterstudy.png"), dpi=110)
    plt.close(fig)
    if a.check and not ok:
        print("FAILED: the badly compacted samples do not spread more")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
