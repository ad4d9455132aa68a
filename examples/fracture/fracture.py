#!/usr/bin/python3
"""Rupture tests of thesis §3.6.2-3.6.4 (Appendices F-G, Table 3.7):
tension of a cylinder, pure bending of a box, torsion of a cylinder, each driven in
displacement past the jump of the broken-bond count, by one of two protocols:
  --protocol static (default): FractureStatic.inp, SolveStatic's incremental failure mode (a
    sequence of static equilibria, the load factor stepped to each next break) up to the
    rupture, where the measured load has fallen by --drop (20%) of its peak;
  --protocol dynamic: Fracture.inp, a slow linear ramp of the end faces' rigid motion with
    Cundall local damping (--iterations, --damping).

Strengths (all from the face sensors, averaged over the two faces):
  tension  sigma_M = N_M / (pi R_M^2),  N_M = (|N_xMax| + |N_xMin|) / 2       (eqs 3.26-3.27)
  bending  sigma_M = (m_fM / I_gZ) h/2, I_gZ = b h^3 / 12                      (F.7-F.12)
  torsion  tau_M   = (m_tM / I_o) R_M,  I_o = pi R_M^4 / 2                     (G.7-G.12)
the strength being the largest value reached up to the rupture (eq 3.27); R_M, b, h are those
of the equivalent cylinder / box of the sample at rest (eqs 3.8-3.9). The samples have wall
surfaces (gx.SURFACE), the box's end faces included. Bending and torsion are compared with
tension (target: within 7%, thesis 6.5% and 0.3%).

Crack orientation (crack()): the main crack is the largest cluster of broken-bond midpoints;
its angle to the axis X (90 degrees: across the axis; 45: the helical crack of torsion) is
given by a plane fitted to the midpoints and by the mean direction of its broken bonds in the
local cylindrical frame (the crack normal in mode I); the check uses the latter, which also
holds for a helical crack.

Writes OUT/results.json and OUT/fracture.png; --check exits 1 when a strength is more than
--tolerance from tension or a crack angle more than --angle-tolerance degrees from its
expected value (90, 90, 45).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402

import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
EXPECTED_ANGLE = {"tension": 90., "bending": 90., "torsion": 45.}
# The face reaction FractureStatic.inp measures: its load of eqs 3.26, F.7 and G.7.
MEASURE = {"tension": "ForceX", "bending": "MomentZ", "torsion": "MomentX"}
CYLINDER = [0.02, 0.0025]       # length, radius [m]
BOX = [0.02, 0.005, 0.005]      # size along x, y, z [m]
STRAIN = 1.6e-3                 # the ramp's largest strain (load factor 1 of the static protocol)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--count", type=int, default=2000, help="elements of each sample")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--cylinder", nargs=2, type=float, default=CYLINDER,
                   metavar=("LENGTH", "RADIUS"))
    p.add_argument("--box", nargs=3, type=float, default=BOX,
                   metavar=("LX", "LY", "LZ"))
    p.add_argument("--cylinder-sample", help="an existing cylinder .gdd instead of cooking")
    p.add_argument("--box-sample", help="an existing box .gdd instead of cooking")
    p.add_argument("--out", default="Results-fracture")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--strain", type=float, default=STRAIN,
                   help="largest strain of the ramp (tension; the outer fibre in bending, "
                        "the equivalent in torsion)")
    p.add_argument("--protocol", choices=("static", "dynamic"), default="static")
    p.add_argument("--iterations", type=int, default=120000,
                   help="dynamic protocol: iterations of each ramp")
    p.add_argument("--damping", type=float, default=0.9)
    p.add_argument("--drop", type=float, default=0.2,
                   help="static protocol: the rupture, where the test stops: the measured "
                        "load has fallen by this fraction of its peak")
    p.add_argument("--tests", default="tension,bending,torsion")
    p.add_argument("--rigid-faces", action="store_true",
                   help="drive the tension and bending faces as rigid bodies (lateral motion "
                        "held) instead of through frictionless plates (only X imposed)")
    p.add_argument("--check", nargs="?", const="all", choices=("all", "angles"),
                   help="exit 1 beyond the tolerances (angles: the crack angles only)")
    p.add_argument("--tolerance", type=float, default=0.07)
    p.add_argument("--angle-tolerance", type=float, default=15.)
    return p.parse_args()


def largest_cluster(points, link):
    """Indices of the largest group of points connected by distances below link (single
    linkage): the main crack when the run also broke bonds elsewhere (e.g. at a face)."""
    n = len(points)
    label = -np.ones(n, dtype=int)
    distance = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    current = 0
    for seed in range(n):
        if label[seed] >= 0:
            continue
        stack, label[seed] = [seed], current
        while stack:
            k = stack.pop()
            for j in np.nonzero((distance[k] < link) & (label < 0))[0]:
                label[j] = current
                stack.append(j)
        current += 1
    biggest = np.argmax(np.bincount(label))
    return np.nonzero(label == biggest)[0]


def crack(final_sample, last_iteration):
    """The crack: the bonds broken up to last_iteration (the failure, see analyse()), two ways.
    plane: the main crack (largest cluster of broken-bond midpoints, linked within 4 mean
      radii), a least-squares plane through its midpoints (normal: the direction of least
      spread), and that plane's angle to the axis X;
    bonds: the crack normal as the mean direction of the broken bonds (mode I: a bond breaks
      along the largest principal stress, normal to the crack), expressed in each bond's local
      cylindrical frame (e_x, e_theta, e_r) so that the helical crack of torsion has one
      normal; the principal direction of the orientation tensor sum(u u^T), and the angle of
      the plane normal to it with the axis."""
    rows = gx.dump(final_sample)
    elements = {int(r["id"]): np.array((r["x"], r["y"], r["z"])) for r in rows}
    mean_radius = float(np.mean([r["radius"] for r in rows]))
    broken = [r for r in gx.dump(final_sample, bonds=True)
              if int(r["broken"]) == 1 and r["broken_iteration"] <= last_iteration]
    if len(broken) < 3:
        return None
    p1 = np.array([elements[int(b["first"])] for b in broken])
    p2 = np.array([elements[int(b["second"])] for b in broken])
    mid = np.array([(b["broken_x"], b["broken_y"], b["broken_z"]) for b in broken])
    main = largest_cluster(mid, 4. * mean_radius)
    centred = mid[main] - mid[main].mean(axis=0)
    normal = np.linalg.svd(centred, full_matrices=False)[2][2]
    plane_angle = math.degrees(math.asin(min(1., abs(normal[0]))))

    u = (p2 - p1) / np.linalg.norm(p2 - p1, axis=1)[:, None]
    theta = np.arctan2(mid[:, 2], mid[:, 1])
    e_theta = np.stack([np.zeros_like(theta), -np.sin(theta), np.cos(theta)], axis=1)
    e_r = np.stack([np.zeros_like(theta), np.cos(theta), np.sin(theta)], axis=1)
    local = np.stack([u[:, 0], np.sum(u * e_theta, axis=1), np.sum(u * e_r, axis=1)], axis=1)
    eigenvalues, eigenvectors = np.linalg.eigh(local[main].T @ local[main])
    crack_normal = eigenvectors[:, -1]
    bond_angle = math.degrees(math.asin(min(1., abs(crack_normal[0]))))
    return {"midpoints": mid, "main": main, "broken_bonds": len(broken),
            "main_crack_bonds": int(len(main)), "main_crack_centre": mid[main].mean(axis=0).tolist(),
            "plane_normal": normal.tolist(), "plane_angle_to_axis_deg": plane_angle,
            "bond_normal_local": crack_normal.tolist(), "bond_angle_to_axis_deg": bond_angle}


def analyse(test, sensors, geometry):
    column = {"tension": ("xMax_ForceX[N]", "xMin_ForceX[N]"),                   # eq 3.26
              "bending": ("xMaxT_TorqueZ[N.m]", "xMinT_TorqueZ[N.m]"),           # F.7-F.9
              "torsion": ("xMaxT_TorqueX[N.m]", "xMinT_TorqueX[N.m]")}[test]     # G.7-G.9
    load = 0.5 * (np.abs(sensors[column[0]]) + np.abs(sensors[column[1]]))
    stress = stress_of(test, load, geometry)
    broken = sensors["Global_BrokenBonds[-]"]
    jump = int(np.argmax(np.diff(broken))) + 1
    peak = int(np.argmax(stress))
    # The failure: up to the first row after the peak where the stress is below half of it.
    below = np.nonzero(stress[peak:] < 0.5 * stress[peak])[0]
    failure_end = peak + (int(below[0]) if len(below) else len(stress) - 1 - peak)
    return {"strength": float(stress[peak]), "failure_end_iteration":
            int(sensors["Iteration[-]"][failure_end]), "peak_iteration": int(sensors["Iteration[-]"][peak]),
            "jump_iteration": int(sensors["Iteration[-]"][jump]),
            "broken_before_jump": int(broken[jump - 1]), "broken_after_jump": int(broken[jump]),
            "broken_at_end": int(broken[-1]), "stress": stress, "broken": broken}


def static_curve(out):
    """static_failure.csv of SolveStatic Mode="Failure": factor, measure, broken."""
    data = np.loadtxt(os.path.join(out, "static_failure.csv"), delimiter=",", skiprows=1,
                      ndmin=2)
    return {"factor": data[:, 0], "measure": data[:, 1], "broken": data[:, 2]}


def stress_of(test, load, geometry):
    """Macroscopic stress of a face load (force or moment magnitude)."""
    if test == "tension":
        return load / (math.pi * geometry["R"] ** 2)                        # eq 3.26
    if test == "bending":
        b, h = geometry["b"], geometry["h"]
        return load / (b * h ** 3 / 12.) * h / 2.                           # F.10-F.11
    R = geometry["R"]
    return load / (math.pi * R ** 4 / 2.) * R                               # G.10-G.11


def analyse_static(test, curve, geometry):
    stress = stress_of(test, np.abs(curve["measure"]), geometry)
    broken = curve["broken"]
    jump = int(np.argmax(np.diff(broken))) + 1 if len(broken) > 1 else 0
    peak = int(np.argmax(stress))
    return {"strength": float(stress[peak]), "peak_factor": float(curve["factor"][peak]),
            "broken_at_peak": int(broken[peak]), "broken_before_jump": int(broken[jump - 1]),
            "broken_after_jump": int(broken[jump]), "broken_at_end": int(broken[-1]),
            "jump_factor": float(curve["factor"][jump]), "stress": stress, "broken": broken,
            "failure_end_iteration": 0}


def samples(a, out, with_box):
    """The cylinder and box of the arguments (--cylinder-sample, --box-sample), or those of
    --cylinder, --box, --count, --seed cooked into OUT/sample (wall surfaces, gx.SURFACE)."""
    cylinder = a.cylinder_sample or os.path.join(out, "sample", f"cylinder_{a.count}_s{a.seed}.gdd")
    box = a.box_sample or os.path.join(out, "sample", f"box_{a.count}_s{a.seed}.gdd")
    if not a.cylinder_sample:
        gx.cook_cylinder(cylinder, a.cylinder[0], a.cylinder[1], a.count, a.seed, a.threads)
    if with_box and not a.box_sample:
        gx.cook_box(box, a.box, a.count, a.seed, a.threads)
    return cylinder, box


def test_setup(test, sample, micro, strain, rigid_faces):
    """The sample's geometry (eqs 3.8-3.9), its face distance d, its info, the -D defines of the
    .inp files common to both protocols (micro parameters, sample, free components) and the
    faces' motion at the end of the ramp (load factor 1 of the static protocol): "u", "phi" or
    "twist"."""
    rows = gx.dump(sample)
    d = gx.face_distance(rows)
    info = gx.sample_info(sample)
    eq = info["equivalent"]
    if test == "bending":
        geometry = {"b": eq["size"][2], "h": eq["size"][1]}
        # Outer fibre strain eps = kappa h/2, relative rotation of the faces kappa d.
        motion = {"phi": strain * 2. / geometry["h"] * d / 2.}
    else:
        geometry = {"R": eq["radius"], "L": eq["length"]}
        if test == "tension":
            motion = {"u": strain * d / 2.}
        else:
            # Shear strain gamma = theta' R = 2 eps (principal strain eps in pure shear, taken
            # as the tensile one at nu ~ 0.2, with margin), relative twist theta' d.
            motion = {"twist": 2. * strain / geometry["R"] * d / 2.}
    defines = gx.micro_defines(micro, failure=True)
    defines["sample"] = sample
    defines["free"] = "" if test == "torsion" or rigid_faces else "YZ"
    return geometry, d, info, defines, motion


def run_test(test, sample, out, micro, a):
    geometry, d, info, defines, motion = test_setup(test, sample, micro, a.strain,
                                                    a.rigid_faces)
    if a.protocol == "static":
        # Load factor 1 = the motion of the whole ramp; SolveStatic steps it by <= 0.05.
        defines.update(motion, measure=MEASURE[test], drop=a.drop)
        results, wall = gx.granoo_run(os.path.join(HERE, "FractureStatic.inp"), out, defines,
                                      a.threads)
        curve = static_curve(out)
        r = analyse_static(test, curve, geometry)
        progress = curve["factor"]
    else:
        defines.update(iterations=a.iterations, damping=a.damping,
                       every=max(1, a.iterations // 1500),
                       **{"rate_" + k: v / a.iterations for k, v in motion.items()})
        results, wall = gx.granoo_run(os.path.join(HERE, "Fracture.inp"), out, defines,
                                      a.threads)
        sensors = gx.read_sensors(os.path.join(out, "Sensors.txt"))
        gx.plot_sensors(os.path.join(out, "Sensors.txt"), "Time", ["Global_BrokenBonds"],
                        os.path.join(out, "broken_bonds.png"),
                        f"{test}: broken bonds against time (thesis Fig 3.25)")
        r = analyse(test, sensors, geometry)
        progress = sensors["Time[s]"]
    final = [f for f in os.listdir(out) if f.startswith("Final_") and f.endswith(".gdd")]
    c = crack(os.path.join(out, sorted(final)[-1]),
              r["failure_end_iteration"] if a.protocol == "dynamic" else math.inf)
    r.update(geometry=geometry, wall_time_s=wall, elements=info["elements"],
             bonds=info["bonds"], time=progress, crack=c, face_distance=d)
    return r


def plot(path, tests):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, len(tests), figsize=(5 * len(tests), 8), squeeze=False)
    for col, (name, r) in enumerate(tests.items()):
        ax = axes[0, col]
        static = "peak_factor" in r
        x = r["time"] if static else r["time"] * 1e6
        ax.plot(x, r["stress"] / 1e6, label="stress")
        ax.set_xlabel("load factor" if static else "t [µs]")
        ax.set_ylabel("macroscopic stress [MPa]")
        ax.set_title(f"{name}: strength {r['strength'] / 1e6:.1f} MPa")
        ax2 = ax.twinx()
        ax2.plot(x, r["broken"], color="r", lw=0.8)
        ax2.set_ylabel("broken bonds", color="r")
        ax = axes[1, col]
        c = r["crack"]
        if c:
            m = c["midpoints"]
            ax.scatter(m[:, 0] * 1e3, m[:, 1] * 1e3, s=3, c="0.7")
            mm = m[c["main"]]
            ax.scatter(mm[:, 0] * 1e3, mm[:, 1] * 1e3, s=5, c=mm[:, 2], cmap="coolwarm")
            ax.set_aspect("equal")
            ax.set_title(f"main crack: plane {c['plane_angle_to_axis_deg']:.0f}°, "
                         f"bonds {c['bond_angle_to_axis_deg']:.0f}° to X", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    a = parse()
    out = os.path.abspath(a.out)
    micro = gx.micro_parameters(a.micro)
    if "failure_stress" not in micro:
        sys.exit(f"error: {a.micro} has no failure_stress")
    tests = [t.strip() for t in a.tests.split(",") if t.strip()]
    unknown = set(tests) - set(EXPECTED_ANGLE)
    if unknown or "tension" not in tests:
        sys.exit(f"error: --tests takes tension (required, the reference), bending, torsion; "
                 f"not {','.join(sorted(unknown)) or a.tests}")
    cylinder, box = samples(a, out, "bending" in tests)
    results = {}
    for test in tests:
        sample = os.path.abspath(box if test == "bending" else cylinder)
        results[test] = run_test(test, sample, os.path.join(out, test), micro, a)

    reference = results["tension"]["strength"]
    summary, ok = {}, True
    for test, r in results.items():
        diff = gx.relative_error(r["strength"], reference)
        angle = r["crack"]["bond_angle_to_axis_deg"] if r["crack"] else math.nan
        plane = r["crack"]["plane_angle_to_axis_deg"] if r["crack"] else math.nan
        angle_ok = abs(angle - EXPECTED_ANGLE[test]) <= a.angle_tolerance
        strength_ok = abs(diff) <= a.tolerance
        ok = ok and angle_ok and (strength_ok or a.check == "angles")
        summary[test] = {k: v for k, v in r.items() if k not in ("stress", "broken", "time")}
        if r["crack"]:
            summary[test]["crack"] = {k: v for k, v in r["crack"].items()
                                      if k not in ("midpoints", "main")}
        summary[test].update(difference_to_tension=diff, expected_angle_deg=EXPECTED_ANGLE[test],
                             angle_within_tolerance=angle_ok,
                             strength_within_tolerance=strength_ok)
        print(f"{test:8s} {r['elements']} elements: strength {r['strength'] / 1e6:7.2f} MPa "
              f"({100 * diff:+.2f} % of tension), broken bonds {r['broken_before_jump']} -> "
              f"{r['broken_after_jump']} at the jump "
              f"({r['broken_at_end']} at the end), crack at {angle:.1f} deg to the axis from the "
              f"bonds, {plane:.1f} from the plane fit (expected {EXPECTED_ANGLE[test]:.0f}), "
              f"{r['wall_time_s']:.0f} s")
    gx.write_json(os.path.join(out, "results.json"),
                  {"tests": summary, "micro_parameters": micro, "tolerance": a.tolerance,
                   "angle_tolerance_deg": a.angle_tolerance, "within_tolerance": ok,
                   "protocol": ("SolveStatic Mode=Failure (incremental static failure)"
                                if a.protocol == "static" else
                                "dynamic displacement ramp with Cundall local damping "
                                f"{a.damping}, {a.iterations} iterations to strain {a.strain}"),
                   "threads": a.threads})
    plot(os.path.join(out, "fracture.png"), results)
    if a.check and not ok:
        print("FAILED: beyond the tolerances")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
