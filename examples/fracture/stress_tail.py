#!/usr/bin/python3
"""Why pure bending reads stronger than tension: the beams' stresses in the elastic rupture
tests of fracture.py (thesis §3.6.2-3.6.4), before any break.

The cylinder in tension and the box in pure bending, with fracture.py's samples, drive and
micro parameters, are solved once far below the first break (FractureStatic.inp stopped at its
first load increment). Each beam's maximum principal stress sigma_I (eqs 3.21-3.23) is taken
per unit of the test's nominal stress sigma_M (eq 3.26 in tension, F.10 in bending):
  * the first break comes at sigma_M = sigma_mu_f / max(sigma_I / sigma_M): the two tests' first
    breaks and their ratio, and the ratio of their k-th largest sigma_I / sigma_M (the tails);
  * the beams along the axis (|u_x| > 0.95): those of the cylinder's span (farther than one
    radius from the driven faces) against those of the box's outer tensile layer (mid-points
    within 1.5 mean radii of the face). Equal means say that F.10's nominal stress loads the
    outermost bonds as eq 3.26's loads the bulk; then bending can only read stronger through
    the tail: far fewer bonds are near the peak stress (the weakest-link effect);
  * the moduli of the two tests over the face distance d: sigma_M / eps (tension) and
    m_fM / (I_gZ kappa) (bending).
Writes OUT/results.json and OUT/stress_tail.png; --check exits 1 when the two means differ by
more than --tolerance.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import fracture  # noqa: E402
import granoo_examples as gx  # noqa: E402

import numpy as np  # noqa: E402

RANKS = (1, 10, 30, 100)
AXIAL = 0.95      # |u_x| of the beams along the axis
LAYER = 1.5       # the box's outer layer, in mean radii from the tensile face
FACTOR = 1e-3     # the load factor of the solve (fracture.STRAIN at 1)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--count", type=int, default=2000, help="elements of each sample")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--cylinder-sample", help="an existing cylinder .gdd instead of cooking")
    p.add_argument("--box-sample", help="an existing box .gdd instead of cooking")
    p.add_argument("--out", default="Results-stress-tail")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--check", action="store_true",
                   help="exit 1 when the mean sigma_I / sigma_M of the axial beams of the "
                        "box's outer layer and of the cylinder's span differ by more than "
                        "--tolerance")
    p.add_argument("--tolerance", type=float, default=0.05)
    p.set_defaults(cylinder=fracture.CYLINDER, box=fracture.BOX)
    return p.parse_args()


def bond_table(final):
    """Mid-points, unit axes and sigma_I / sigma_mu_f of the unbroken beams, mean radius."""
    elements = gx.dump(final)
    position = {int(e["id"]): np.array([e["x"], e["y"], e["z"]]) for e in elements}
    bonds = [b for b in gx.dump(final, bonds=True) if b["type"] == "Beam" and not b["broken"]]
    p1 = np.array([position[int(b["first"])] for b in bonds])
    p2 = np.array([position[int(b["second"])] for b in bonds])
    axis = (p2 - p1) / np.linalg.norm(p2 - p1, axis=1)[:, None]
    ratio = np.array([b["stress_ratio"] for b in bonds])
    return 0.5 * (p1 + p2), axis, ratio, float(np.mean([e["radius"] for e in elements]))


def elastic_test(test, sample, out, micro, threads):
    geometry, d, info, defines, motion = fracture.test_setup(test, sample, micro,
                                                             fracture.STRAIN, False)
    defines.update(motion, measure=fracture.MEASURE[test], drop=0.2, increment=FACTOR,
                   max_factor=1.5 * FACTOR)
    gx.granoo_run(os.path.join(fracture.HERE, "FractureStatic.inp"), out, defines, threads)
    curve = fracture.static_curve(out)
    factor, load = curve["factor"][-1], abs(curve["measure"][-1])
    nominal = fracture.stress_of(test, load, geometry)
    mid, axis, ratio, mean_radius = bond_table(os.path.join(out, "Final_00000000.gdd"))
    stress = ratio * micro["failure_stress"] / nominal      # sigma_I / sigma_M
    axial = np.abs(axis[:, 0]) > AXIAL
    # sigma_M over the strain over d: E in tension, m_fM h / (2 I_gZ) / (kappa h/2) in bending.
    modulus = nominal / (factor * fracture.STRAIN)
    if test == "tension":
        population = axial & (np.abs(mid[:, 0]) < d / 2. - geometry["R"])
    else:
        # The tensile face is the one whose axial beams are stretched.
        top = mid[:, 1] > 0.
        side = 1. if np.mean(stress[axial & top]) > np.mean(stress[axial & ~top]) else -1.
        population = axial & (side * mid[:, 1] > geometry["h"] / 2. - LAYER * mean_radius)
    ranked = np.sort(stress)[::-1]
    return {"elements": info["elements"], "bonds": int(len(stress)),
            "mean_radius": mean_radius, "nominal_at_solve": nominal,
            "first_break_nominal": micro["failure_stress"] / ranked[0],
            "ranked": {str(k): float(ranked[k - 1]) for k in RANKS},
            "axial_population": int(population.sum()),
            "axial_mean": float(np.mean(stress[population])),
            "axial_p99": float(np.percentile(stress[population], 99)),
            "modulus_over_d": modulus, "face_distance": d, "geometry": geometry,
            "stress": stress, "population": population}


def plot(path, tests):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, r in tests.items():
        ranked = np.sort(r["stress"])[::-1][:3000]
        left.semilogx(np.arange(1, len(ranked) + 1), ranked,
                      label=f"{name}: first break at {r['first_break_nominal'] / 1e6:.1f} MPa")
        right.hist(r["stress"][r["population"]], bins=40, density=True, histtype="step",
                   label=f"{name}: {r['axial_population']} axial beams, "
                         f"mean {r['axial_mean']:.2f}")
    left.set_xlabel("rank of the beam")
    left.set_ylabel("σ_I / σ_M")
    left.set_title("the most stressed beams", fontsize=10)
    right.set_xlabel("σ_I / σ_M")
    right.set_ylabel("density")
    right.set_title("axial beams: cylinder's span, box's outer tensile layer", fontsize=10)
    for ax in (left, right):
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    a = parse()
    out = os.path.abspath(a.out)
    micro = gx.micro_parameters(a.micro)
    cylinder, box = fracture.samples(a, out, True)
    tests = {test: elastic_test(test, os.path.abspath(sample), os.path.join(out, test), micro,
                                a.threads)
             for test, sample in (("tension", cylinder), ("bending", box))}
    t, b = tests["tension"], tests["bending"]
    means = gx.relative_error(b["axial_mean"], t["axial_mean"])
    summary = {
        "tests": {k: {n: v for n, v in r.items() if n not in ("stress", "population")}
                  for k, r in tests.items()},
        "first_break_bending_over_tension": b["first_break_nominal"] / t["first_break_nominal"],
        "tail_tension_over_bending": {k: t["ranked"][k] / b["ranked"][k] for k in t["ranked"]},
        "axial_mean_bending_vs_tension": means,
        "modulus_bending_over_tension": b["modulus_over_d"] / t["modulus_over_d"],
        "outer_layer_factor": 1. - 2. * b["mean_radius"] / b["geometry"]["h"],
        "tolerance": a.tolerance, "within_tolerance": abs(means) <= a.tolerance}
    gx.write_json(os.path.join(out, "results.json"), summary)
    plot(os.path.join(out, "stress_tail.png"), tests)
    for name, r in tests.items():
        print(f"{name:8s} {r['elements']} elements: first break at "
              f"{r['first_break_nominal'] / 1e6:.2f} MPa; sigma_I/sigma_M of ranks "
              f"{', '.join(map(str, RANKS))}: "
              f"{', '.join(f'{v:.3f}' for v in r['ranked'].values())}; {r['axial_population']} "
              f"axial beams, mean {r['axial_mean']:.3f}, 99th percentile {r['axial_p99']:.3f}; "
              f"modulus over d {r['modulus_over_d'] / 1e9:.2f} GPa")
    print(f"bending / tension: first break {summary['first_break_bending_over_tension']:.3f}, "
          f"tail (tension / bending) "
          f"{', '.join(f'{v:.3f}' for v in summary['tail_tension_over_bending'].values())}; "
          f"axial means {100 * means:+.2f}%; moduli {summary['modulus_bending_over_tension']:.3f}"
          f" (outer-layer factor 1 - 2 r/h = {summary['outer_layer_factor']:.3f})")
    if a.check and not summary["within_tolerance"]:
        print("FAILED: the axial means differ by more than the tolerance")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
