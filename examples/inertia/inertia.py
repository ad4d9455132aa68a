#!/usr/bin/python3
"""The 1D inertia study of thesis §3.5.1 and Appendix E (Fig 3.21-3.22): a chain of
N spheres of radius R (cooker chain), the first clamped, the last given a small velocity and
released (examples/dynamics/Vibration.inp, no damping), in tension, bending and torsion. The
first-mode period of the free end (FFT peak, as examples/dynamics) is compared with the
clamped-free beam theory:
  T_tension = 4 L sqrt(rho/E)                          (thesis eq 3.15)
  T_bending = (2 pi / 1.8751^2) L^2 sqrt(rho S/(E I))  (clamped-free; GAP-12)
  T_torsion = 4 L sqrt(rho/G)                          (eq 3.17)
with the bonds' parameters equal to the macroscopic ones (eq 3.19: E_mu = E, nu_mu = nu,
r_mu = R), L = 2 R (N - 1) (clamp-to-tip centre distance, docs/decisions.md) and the sphere
density from the mass equality, rho_mu = (3/4) rho L / (N R) (eq 3.18), or, for torsion, also
from the inertia equality, rho_mu = (15/16) rho L / (N R) (Appendix E, E.7 with its 1/R).
Appendix E predicts T_torsion(mass) / T_theory -> sqrt(12/15) = 0.894 and
T_torsion(inertia) -> 1.

Writes OUT/results.json and OUT/inertia.png; --check exits 1 unless, at the largest N, the
tension and inertia-equivalent torsion periods are within --tolerance of theory and the
mass-equivalent torsion period within --tolerance of sqrt(12/15) times theory.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402
import beam_theory as bt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
VIBRATION = os.path.join(HERE, "..", "dynamics", "Vibration.inp")
# Silica (thesis Table 1.3); a 1D chain needs no calibration (eq 3.19).
E, NU, RHO = 72.5e9, 0.17, 2201.


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--counts", default="2,3,5,7,10,14,20")
    p.add_argument("--radius", type=float, default=1e-3)
    p.add_argument("--periods", type=float, default=12.)
    p.add_argument("--out", default="Results-inertia")
    p.add_argument("--check", action="store_true")
    p.add_argument("--tolerance", type=float, default=0.01)
    return p.parse_args()


def main():
    a = parse()
    out = os.path.abspath(a.out)
    counts = [int(c) for c in a.counts.split(",")]
    R = a.radius
    cases = {"tension": ({"vx": 1e-3}, "xMax_DisplacementX[m]", 0.75),
             "bending": ({"vy": 1e-3}, "xMax_DisplacementY[m]", 0.75),
             "torsion_mass": ({"wx": 1e-3 / R}, "xMax_RotationX[rad]", 0.75),
             "torsion_inertia": ({"wx": 1e-3 / R}, "xMax_RotationX[rad]", 15. / 16.)}
    rows = []
    for n in counts:
        sample = os.path.join(out, "samples", f"chain_{n}.gdd")
        if not os.path.exists(sample):
            os.makedirs(os.path.dirname(sample), exist_ok=True)
            gx.run([gx.binary("cooker"), "chain", "--count", n, "--radius", R, "--out", sample])
        L = 2. * R * (n - 1)
        theory = {"tension": bt.period_tension(L, E, RHO),
                  "bending": bt.period_bending_euler(L, E, RHO, R),
                  "torsion_mass": bt.period_torsion(L, E, NU, RHO)}
        theory["torsion_inertia"] = theory["torsion_mass"]
        row = {"N": n, "L": L}
        for name, (excitation, column, factor) in cases.items():
            density = factor * RHO * L / (n * R)                    # eqs 3.18 / E.7
            defines = {"young": E, "poisson": NU, "radius_ratio": 1., "density": density}
            run_dir = os.path.join(out, f"{name}_{n}")
            # Time step first (a 20-iteration run), then the vibration.
            gx.granoo_run(VIBRATION, run_dir, dict(defines, sample=sample, iterations=20,
                                                   every=10, **excitation))
            dt = gx.read_sensors(os.path.join(run_dir, "Sensors.txt"))["Time[s]"][1] / 10.
            every = max(1, int(theory[name] / dt / 64))
            iterations = int(a.periods * theory[name] / dt / every + 1) * every
            gx.granoo_run(VIBRATION, run_dir, dict(defines, sample=sample, iterations=iterations,
                                                   every=every, **excitation))
            s = gx.read_sensors(os.path.join(run_dir, "Sensors.txt"))
            t = s["Time[s]"]
            f, _, _ = gx.spectral_peak(s[column], t[1] - t[0])
            row[name] = {"period": 1. / f, "theory": theory[name],
                         "ratio": 1. / f / theory[name], "density": density}
        rows.append(row)
        print(f"N = {n:3d}: T/T_theory  tension {row['tension']['ratio']:.4f}  bending "
              f"{row['bending']['ratio']:.4f}  torsion (mass) {row['torsion_mass']['ratio']:.4f}"
              f"  torsion (inertia) {row['torsion_inertia']['ratio']:.4f}")

    last = rows[-1]
    appendix_e = math.sqrt(12. / 15.)
    checks = {"tension": abs(last["tension"]["ratio"] - 1.),
              "torsion_inertia": abs(last["torsion_inertia"]["ratio"] - 1.),
              "torsion_mass_vs_appendix_E": abs(last["torsion_mass"]["ratio"] / appendix_e - 1.)}
    ok = all(v <= a.tolerance for v in checks.values())
    gx.write_json(os.path.join(out, "results.json"),
                  {"material": {"young_modulus": E, "poisson_ratio": NU, "density": RHO},
                   "radius": R, "chains": rows, "appendix_E_ratio": appendix_e,
                   "deviation_at_largest_N": checks, "tolerance": a.tolerance,
                   "within_tolerance": ok})

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    n = [r["N"] for r in rows]
    for name, style in (("tension", "o-"), ("bending", "s-"), ("torsion_mass", "^-"),
                        ("torsion_inertia", "v-")):
        ax.plot(n, [r[name]["ratio"] for r in rows], style, label=name.replace("_", ", "))
    ax.axhline(1., color="k", lw=0.8)
    ax.axhline(appendix_e, color="k", ls="--", lw=0.8, label="sqrt(12/15) (Appendix E)")
    ax.set_xlabel("N (spheres in the chain)")
    ax.set_ylabel("T_DEM / T_theory")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "inertia.png"), dpi=110)
    plt.close(fig)
    if a.check and not ok:
        print("FAILED:", checks)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
