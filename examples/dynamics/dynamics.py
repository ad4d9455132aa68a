#!/usr/bin/python3
"""Dynamic validation of thesis §3.5.2 (Table 3.6) on a clamped-free cylinder.

1. The sample's own E_M, nu_M, L0, R0 from the quasi-static tension test
   (examples/tension/Tension.inp) and the density of its equivalent continuum,
   rho_M = total mass / (pi R0^2 L0).
2. Vibration.inp three times (face xMin clamped, face xMax released with a small rigid
   velocity, no damping): along X (tension), along Y (bending about Z), about X (torsion). The
   first-mode period is the highest peak of the FFT of the free face's mean displacement X,
   displacement Y and rotation X (Hann window, zero padding, Gaussian peak interpolation),
   compared with the clamped-free beam theory on the equivalent cylinder:
     tension  T = 4 L sqrt(rho/E)                                     (thesis eq 3.15)
     bending  the first mode of a Timoshenko beam (shear deformation and rotary inertia,
              beam_theory.py: +3.2% on the Euler-Bernoulli period at L = 8 R), the
              Euler-Bernoulli T = (2 pi / 1.8751^2) L^2 sqrt(rho S / (E I)) beside it (eq 3.16
              as printed is the pinned-pinned period, docs/decisions.md, "1D chains")
     torsion  T = 4 L sqrt(rho/G), G = E / (2 (1 + nu))                (eq 3.17)
   with S = pi R0^2, I = pi R0^4 / 4, E = E_M, nu = nu_M, rho = rho_M and L = L0: the
   equivalent cylinder (eqs 3.8-3.9), whose tension stiffness is the sample's by the
   definition of E_M (eq 3.11) and whose mass is the sample's by that of rho_M. The figures
   with L = d, the distance between the centroids of the faces xMin and xMax, are also written
   (docs/decisions.md, "Calibration examples").
3. Shock.inp (face xMax driven at a constant velocity v from t = 0, the rest free): the
   velocity of xMin jumps from 0 to -2 v when the compression step arrives (reflection at a free
   end), the piston force from +F0 to -F0 when the reflected wave comes back. A step through a
   weakly dispersive medium (lattice and lateral inertia: omega = c k - beta k^3) arrives as the
   Airy integral, whose value at the point moving at c is exactly 1/3 of the jump: t1 is the
   time at which the velocity of xMin reaches 1/3 of -2 v, t2 the time at which the force has
   fallen by 1/3 of 2 F0. c = d / t1 and c = 2 d / t2 (d: the distance between the faces
   whose motion and force are recorded) are compared with c = sqrt(E/rho) (eq 3.20).

Writes OUT/results.json and OUT/dynamics.png. --check exits 1 when a figure is beyond the
tolerances (tension, torsion, shock 1%; bending 5%, the targets of issue 5) or as given.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402
import beam_theory as bt  # noqa: E402

import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sample", help="a cooked cylinder (.gdd, axis X, sets xMin xMax radius); "
                   "default: cook one with --count/--length/--radius/--seed")
    p.add_argument("--count", type=int, default=2000)
    p.add_argument("--length", type=float, default=0.02)
    p.add_argument("--radius", type=float, default=0.0025)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="Results-dynamics")
    p.add_argument("--micro", default=gx.MICRO_FILE, help="micro parameters (JSON)")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--periods", type=float, default=20.,
                   help="simulated duration, in expected tension and torsion periods")
    p.add_argument("--bending-periods", type=float, default=10.)
    p.add_argument("--modes", default="tension,bending,torsion,shock",
                   help="the tests to run (a comma-separated subset)")
    p.add_argument("--check", action="store_true", help="exit 1 beyond the tolerances")
    p.add_argument("--tolerance", type=float, default=0.01,
                   help="tension, torsion and shock tolerance (relative)")
    p.add_argument("--bending-tolerance", type=float, default=0.05)
    return p.parse_args()


def time_step(sample, out, defines):
    results, _ = gx.granoo_run(os.path.join(HERE, "Vibration.inp"), out,
                               dict(defines, sample=sample, iterations=20, every=10))
    sensors = gx.read_sensors(os.path.join(out, "Sensors.txt"))
    return sensors["Time[s]"][1] / 10.


def vibration(sample, out, defines, dt, period, periods, excitation, threads):
    every = max(1, int(period / dt / 64))
    iterations = int(periods * period / dt / every + 1) * every
    results, wall = gx.granoo_run(os.path.join(HERE, "Vibration.inp"), out,
                                  dict(defines, sample=sample, iterations=iterations,
                                       every=every, **excitation), threads)
    return gx.read_sensors(os.path.join(out, "Sensors.txt")), wall, iterations


def first_crossing(t, y, level, start=0):
    """First time after index start where y crosses level (linear interpolation)."""
    above = (y - level) > 0
    for k in range(start + 1, len(y)):
        if above[k] != above[k - 1]:
            return t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]), k
    return math.nan, len(y)


def shock(sample, out, defines, dt, distance, c_expected, speed, threads):
    every = 2
    iterations = int(2.6 * distance / c_expected / dt / every + 1) * every
    results, wall = gx.granoo_run(os.path.join(HERE, "Shock.inp"), out,
                                  dict(defines, sample=sample, iterations=iterations,
                                       every=every, speed=speed), threads)
    s = gx.read_sensors(os.path.join(out, "Sensors.txt"))
    t = s["Time[s]"]
    v = np.gradient(s["xMin_DisplacementX[m]"], t)
    # Arrival: 1/3 of the jump of the free end's velocity, 0 -> -2 speed (Airy front).
    t1, _ = first_crossing(t, v, -2. * speed / 3.)
    force = s["xMax_ForceX[N]"]
    window = (t > 0.5 * t1) & (t < 1.5 * t1)
    plateau = float(np.median(force[window]))
    # Return: 1/3 of the fall of the piston force, +F0 -> -F0.
    t2, _ = first_crossing(t, force, plateau / 3., start=int(np.searchsorted(t, 1.5 * t1)))
    return {"t": t, "v": v, "force": force, "t1": t1, "t2": t2, "plateau_force": plateau,
            "wall": wall, "iterations": iterations}


def plot(path, runs, spectra, shock_data, theory, measured):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = [n for n in ("tension", "bending", "torsion") if n in runs]
    fig, axes = plt.subplots(2, max(1, len(names)), figsize=(4.7 * max(1, len(names)), 7.5),
                             squeeze=False)
    for col, name in enumerate(names):
        t, y, label = runs[name]
        ax = axes[0, col]
        ax.plot(t * 1e6, y, lw=0.6)
        ax.set_xlabel("t [µs]")
        ax.set_ylabel(label)
        ax.set_title(f"{name}: free face")
        ax = axes[1, col]
        f, a = spectra[name]
        f1 = 1. / measured[name]
        keep = f < 6. * f1
        ax.semilogy(f[keep] * 1e-3, a[keep] / a[keep].max(), lw=0.8)
        ax.axvline(1e-3 / theory[name], color="k", ls="--", lw=0.8, label="theory")
        ax.axvline(1e-3 * f1, color="r", ls=":", lw=1., label="FFT peak")
        ax.set_xlabel("f [kHz]")
        ax.set_ylabel("|FFT| (normalised)")
        ax.set_ylim(1e-4, 2)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    if shock_data is None:
        return

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(shock_data["t"] * 1e6, shock_data["v"], lw=0.8)
    ax[0].axvline(shock_data["t1"] * 1e6, color="r", ls=":", label="arrival t1")
    ax[0].axvline(theory["shock_arrival"] * 1e6, color="k", ls="--", lw=0.8,
                  label="d / sqrt(E/rho)")
    ax[0].set_xlabel("t [µs]")
    ax[0].set_ylabel("mean velocity of xMin, X [m/s]")
    ax[0].legend(fontsize=8)
    ax[1].plot(shock_data["t"] * 1e6, shock_data["force"], lw=0.8)
    ax[1].axvline(shock_data["t2"] * 1e6, color="r", ls=":", label="return t2")
    ax[1].set_xlabel("t [µs]")
    ax[1].set_ylabel("force on the piston face xMax, X [N]")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path.replace(".png", "_shock.png"), dpi=110)
    plt.close(fig)


def main():
    a = parse()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    micro = gx.micro_parameters(a.micro)
    sample = gx.cylinder_sample(a, out)
    defines = gx.micro_defines(micro)

    elastic = gx.elastic_properties(sample, os.path.join(out, "tension"), micro, a.threads)
    E, nu, L, R = (elastic[k] for k in ("young_modulus", "poisson_ratio", "L0", "R0"))
    rho = gx.continuum_density(sample, micro["density"], L, R)
    distance = gx.face_distance(gx.dump(sample))

    modes = [m for m in a.modes.split(",") if m]

    def periods(length):
        p = {"tension": bt.period_tension(length, E, rho),
             "torsion": bt.period_torsion(length, E, nu, rho)}
        if "bending" in modes:  # an eigenproblem of ~800 unknowns: only when it is run
            p["bending"] = bt.period_bending_timoshenko(length, E, nu, rho, R)
        return p
    theory = periods(L)
    theory["wave_speed"] = math.sqrt(E / rho)                                       # eq 3.20
    theory["shock_arrival"] = distance / theory["wave_speed"]
    theory_d = periods(distance)
    euler = {"with_L0": bt.period_bending_euler(L, E, rho, R),
             "with_d": bt.period_bending_euler(distance, E, rho, R)}

    dt = time_step(sample, os.path.join(out, "timestep"), defines)
    speed = 1e-6 * theory["wave_speed"] * 2.  # strain speed/c = 2e-6
    excitations = {"tension": ({"vx": speed}, "xMax_DisplacementX[m]", a.periods),
                   "bending": ({"vy": speed}, "xMax_DisplacementY[m]", a.bending_periods),
                   "torsion": ({"wx": speed / R}, "xMax_RotationX[rad]", a.periods)}
    if set(modes) - set(excitations) - {"shock"} or not modes:
        sys.exit(f"error: --modes takes tension, bending, torsion, shock; not {a.modes}")
    measured, runs, spectra, info = {}, {}, {}, {}
    for name, (excitation, column, periods) in excitations.items():
        if name not in modes:
            continue
        s, wall, iterations = vibration(sample, os.path.join(out, name), defines, dt,
                                        theory[name], periods, excitation, a.threads)
        t = s["Time[s]"]
        f, freqs, spectrum = gx.spectral_peak(s[column], t[1] - t[0])
        measured[name] = 1. / f
        runs[name] = (t, s[column], column)
        spectra[name] = (freqs, spectrum)
        info[name] = {"iterations": iterations, "wall_time_s": wall,
                      "recorded_periods": t[-1] / measured[name]}

    sh = None
    if "shock" in modes:
        sh = shock(sample, os.path.join(out, "shock"), defines, dt, distance,
                   theory["wave_speed"], speed, a.threads)
        measured["wave_speed"] = distance / sh["t1"]
        measured["wave_speed_return"] = 2. * distance / sh["t2"]
        info["shock"] = {"iterations": sh["iterations"], "wall_time_s": sh["wall"],
                         "t1": sh["t1"], "t2": sh["t2"], "plateau_force": sh["plateau_force"]}

    tolerance = {"tension": a.tolerance, "torsion": a.tolerance, "wave_speed": a.tolerance,
                 "bending": a.bending_tolerance}
    tolerance = {k: v for k, v in tolerance.items() if k in measured}
    errors = {k: gx.relative_error(measured[k], theory[k]) for k in tolerance}
    if "wave_speed_return" in measured:
        errors["wave_speed_return"] = gx.relative_error(measured["wave_speed_return"],
                                                        theory["wave_speed"])
    ok = all(abs(errors[k]) <= tolerance[k] for k in tolerance)
    errors_d = {k: gx.relative_error(measured[k], theory_d[k]) for k in theory_d
                if k in measured}
    errors_euler = ({k: gx.relative_error(measured["bending"], v) for k, v in euler.items()}
                    if "bending" in measured else {})
    meta = gx.sample_info(sample)
    results = {
        "sample": {"file": sample, "elements": meta["elements"], "bonds": meta["bonds"],
                   "coordination": meta["coordination"]},
        "micro_parameters": micro,
        "equivalent_continuum": {"young_modulus": E, "poisson_ratio": nu,
                                 "shear_modulus": bt.shear_modulus(E, nu),
                                 "density": rho, "L0": L, "R0": R,
                                 "face_centroid_distance": distance},
        "length_in_theory": "L0",
        "time_step": dt,
        "theory": theory, "measured": measured, "relative_error": errors,
        "theory_with_d": theory_d, "relative_error_with_d": errors_d,
        "bending_euler_bernoulli": euler, "relative_error_bending_euler_bernoulli": errors_euler,
        "tolerance": tolerance, "within_tolerance": ok, "runs": info,
        "threads": a.threads,
    }
    gx.write_json(os.path.join(out, "results.json"), results)
    plot(os.path.join(out, "dynamics.png"), runs, spectra, sh, theory, measured)
    print(f"sample {meta['elements']} elements: E_M = {E / 1e9:.3f} GPa, nu_M = {nu:.4f}, "
          f"rho_M = {rho:.1f} kg/m^3, L0 = {L * 1e3:.4f} mm, R0 = {R * 1e3:.4f} mm")
    for k in [m for m in ("tension", "bending", "torsion", "wave_speed", "wave_speed_return")
              if m in measured]:
        ref = theory["wave_speed" if k.startswith("wave") else k]
        with_d = (f" (with L = d: {100 * errors_d[k]:+.2f} %)" if k in errors_d else "")
        extra = (f"; Euler-Bernoulli {100 * errors_euler['with_L0']:+.2f} % (with d: "
                 f"{100 * errors_euler['with_d']:+.2f} %)" if k == "bending" else "")
        print(f"  {k:18s} measured {measured[k]:.6g}  theory {ref:.6g}  error "
              f"{100 * errors[k]:+.2f} %{with_d}{extra}")
    if a.check and not ok:
        print("FAILED: beyond the tolerances", tolerance)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
