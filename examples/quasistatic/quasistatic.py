#!/usr/bin/python3
"""Quasi-static validation against beam theory (thesis §3.4.4, Table 3.5) on a
clamped cylinder, each equilibrium solved exactly by SolveStatic (docs/decisions.md, "Static
solver"; the thesis relaxes it dynamically).

1. Tension (Static.inp, force along X): the sample's own E_M, nu_M, L0, R0 (eqs 3.8-3.12).
   The gauge section's E_M (the middle of the sample, as an extensometer measures it,
   docs/decisions.md "Gauge section") is compared with the target Young's modulus of the
   calibration (--target-young, silica 72.5 GPa): the tension criterion of Table 3.5 depends on
   the micro parameters. The whole-length E_M (eq 3.11) is written beside it.
2. Bending (Static.inp, total force F along Y on the free face xMax): the free face's mean
   deflection against the cantilever tip deflection of a Timoshenko beam,
   F L^3 / (3 E I) + F L / (kappa G S), kappa = 6 (1 + nu) / (7 + 6 nu) (Euler-Bernoulli's
   F L^3 / (3 E I) is also given: at L = 8 R it leaves out 3% of the deflection).
3. Torsion (StaticTwist.inp, rotation phi about X imposed on xMax): the torque it receives against
   M = G Io phi / L, G = E_M / (2 (1 + nu_M)), Io = pi R0^4 / 2.
The beam is the sample's equivalent cylinder (eqs 3.8-3.9): L = L0, R = R0, E = E_M, nu = nu_M,
the cylinder whose tension stiffness is the sample's by the definition of E_M (eq 3.11 takes the
strain over L0). The figures with L = d, the distance between the face centroids, are also
written (docs/decisions.md, "Calibration examples").

Writes OUT/results.json and OUT/quasistatic.png; --check exits 1 when bending or torsion is
beyond --tolerance (default 4%, issue 5).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402
import beam_theory as bt  # noqa: E402


HERE = os.path.dirname(os.path.abspath(__file__))


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sample", help="a cooked cylinder (.gdd, axis X); default: cook one")
    p.add_argument("--count", type=int, default=2000)
    p.add_argument("--length", type=float, default=0.02)
    p.add_argument("--radius", type=float, default=0.0025)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="Results-quasistatic")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--strain", type=float, default=1e-4, help="largest strain of the loads")
    p.add_argument("--target-young", type=float, default=72.5e9)
    p.add_argument("--tests", default="bending,torsion")
    p.add_argument("--check", action="store_true")
    p.add_argument("--tolerance", type=float, default=0.04)
    return p.parse_args()


def main():
    a = parse()
    out = os.path.abspath(a.out)
    micro = gx.micro_parameters(a.micro)
    tests = [t.strip() for t in a.tests.split(",") if t.strip()]
    if set(tests) - {"bending", "torsion"}:
        sys.exit(f"error: --tests takes bending and/or torsion, not {a.tests}")
    sample = gx.cylinder_sample(a, out)
    elastic = gx.elastic_properties(sample, os.path.join(out, "tension"), micro, a.threads)
    E, nu, L0, R = (elastic[k] for k in ("young_modulus", "poisson_ratio", "L0", "R0"))
    I = bt.section(R)[1]
    d = gx.face_distance(gx.dump(sample))
    defines = dict(gx.micro_defines(micro), sample=sample)
    gauge_E, gauge_nu = elastic["gauge_young_modulus"], elastic["gauge_poisson_ratio"]
    results = {"tension": {"gauge_young_modulus": gauge_E, "gauge_poisson_ratio": gauge_nu,
                           "young_modulus": E, "poisson_ratio": nu,
                           "target_young_modulus": a.target_young,
                           "relative_error": gx.relative_error(gauge_E, a.target_young),
                           "relative_error_whole_length": gx.relative_error(E, a.target_young)}}
    if "bending" in tests:
        # Tip force giving the largest bending strain a.strain at the clamp: F L R / I = E eps.
        F = a.strain * E * I / (R * d)
        r, wall = gx.granoo_run(os.path.join(HERE, "Static.inp"), os.path.join(out, "bending"),
                                dict(defines, fx=0, fy=F), a.threads)
        s = gx.read_sensors(os.path.join(out, "bending", "Sensors.txt"))
        deflection = float(s["xMax_DisplacementY[m]"][-1])
        timoshenko = bt.tip_deflection_timoshenko(F, L0, E, nu, R)
        euler = bt.tip_deflection_euler(F, L0, E, R)
        results["bending"] = {
            "force": F, "deflection": deflection, "theory": timoshenko,
            "relative_error": gx.relative_error(deflection, timoshenko),
            "euler_bernoulli": euler,
            "relative_error_euler_bernoulli": gx.relative_error(deflection, euler),
            "relative_error_with_d": gx.relative_error(
                deflection, bt.tip_deflection_timoshenko(F, d, E, nu, R)),
            "relative_error_euler_bernoulli_with_d": gx.relative_error(
                deflection, bt.tip_deflection_euler(F, d, E, R)),
            "wall_time_s": wall}
    if "torsion" in tests:
        phi = a.strain * d / R  # surface shear strain gamma = phi R / L
        r, wall = gx.granoo_run(os.path.join(HERE, "StaticTwist.inp"),
                                os.path.join(out, "torsion"), dict(defines, twist=phi), a.threads)
        s = gx.read_sensors(os.path.join(out, "torsion", "Sensors.txt"))
        torque = -float(s["xMax_TorqueX[N.m]"][-1])  # the face receives -M from the sample
        theory = bt.torque(phi, L0, E, nu, R)
        results["torsion"] = {
            "rotation": phi, "torque": torque, "theory": theory,
            "relative_error": gx.relative_error(torque, theory),
            "relative_error_with_d": gx.relative_error(torque, bt.torque(phi, d, E, nu, R)),
            "wall_time_s": wall}

    ok = all(abs(results[t]["relative_error"]) <= a.tolerance for t in tests)
    info = gx.sample_info(sample)
    gx.write_json(os.path.join(out, "results.json"), {
        "sample": {"file": sample, "elements": info["elements"], "bonds": info["bonds"],
                   "coordination": info["coordination"]},
        "equivalent_cylinder": {"L0": L0, "R0": R, "face_centroid_distance": d},
        "micro_parameters": micro, "tests": results, "tolerance": a.tolerance,
        "within_tolerance": ok, "threads": a.threads})

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = ["tension"] + tests
    values = [100 * results[t]["relative_error"] for t in names]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.bar(names, values, color=["0.6"] + ["C0"] * len(tests))
    ax.axhspan(-100 * a.tolerance, 100 * a.tolerance, color="g", alpha=0.15,
               label=f"±{100 * a.tolerance:g} %")
    for k, v in enumerate(values):
        ax.text(k, v, f"{v:+.2f} %", ha="center", va="bottom" if v >= 0 else "top")
    ax.set_ylabel("DEM / theory - 1 [%]")
    ax.set_title(f"{info['elements']} elements (tension: gauge E_M vs "
                 f"{a.target_young / 1e9:g} GPa)",
                 fontsize=9)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "quasistatic.png"), dpi=110)
    plt.close(fig)

    print(f"sample {info['elements']} elements: gauge section E_M = {gauge_E / 1e9:.3f} GPa "
          f"({100 * results['tension']['relative_error']:+.2f} % of the target "
          f"{a.target_young / 1e9:g} GPa), nu_M = {gauge_nu:.4f}; whole length E_M = "
          f"{E / 1e9:.3f} GPa, nu_M = {nu:.4f}")
    for t in tests:
        r = results[t]
        extra = (f"; Euler-Bernoulli {100 * r['relative_error_euler_bernoulli']:+.2f} % (with d: "
                 f"{100 * r['relative_error_euler_bernoulli_with_d']:+.2f} %)"
                 if t == "bending" else "")
        print(f"  {t:8s} {100 * r['relative_error']:+.2f} % of beam theory (with L = d: "
              f"{100 * r['relative_error_with_d']:+.2f} %){extra}")
    if a.check and not ok:
        print("FAILED: beyond the tolerance", a.tolerance)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
