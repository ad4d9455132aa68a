#!/usr/bin/python3
"""Elastic isotropy of a cooked box (issue 5, item 3): E along x, y and z from three static
tension tests (AxialStatic.inp: one face clamped, the other pulled through a rigid plate by a
strain of 1e-4), E_a = (F / A_a) / (dL_a / L_a), F the support reaction, with L_a the box size
along a and A_a the product of the two others (the nominal size given to 'cooker box --size';
the same convention on every axis, so the ratios do not depend on it). Writes OUT/results.json
with E_x, E_y, E_z and their largest relative difference, and OUT/isotropy.png.

  isotropy.py [--sample box.gdd --size LX LY LZ] [--count N --seed S --method M] --out DIR
              [--micro FILE] [--strain S] [--check] [--tolerance 0.03]

Without --sample it cooks a 10 mm cube of N elements (default 10,000) with --method (default
growth: the dynamic method's last rearrangement under the pressure wall makes the box stiffer
along x, README.md).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as gx  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def parse():
    p = argparse.ArgumentParser()
    p.add_argument("--sample", help="a cooked box (.gdd); default: cook one")
    p.add_argument("--size", type=float, nargs=3, default=[0.01, 0.01, 0.01])
    p.add_argument("--count", type=int, default=10000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--method", choices=("growth", "dynamic"), default="growth")
    p.add_argument("--out", default="Results-isotropy")
    p.add_argument("--micro", default=gx.MICRO_FILE)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--strain", type=float, default=1e-4)
    p.add_argument("--check", action="store_true", help="exit 1 beyond --tolerance")
    p.add_argument("--tolerance", type=float, default=0.03)
    return p.parse_args()


def modulus(a, sample, micro, k):
    axis = "xyz"[k]
    area = a.size[(k + 1) % 3] * a.size[(k + 2) % 3]
    defines = dict(gx.micro_defines(micro), sample=sample, axis=axis,
                   free="XYZ".replace("XYZ"[k], ""))
    defines["u" + axis] = a.strain * a.size[k]
    out = os.path.join(a.out, axis)
    gx.granoo_run(os.path.join(HERE, "AxialStatic.inp"), out, defines, a.threads)
    s = {name.split("[")[0]: v for name, v in gx.read_sensors(os.path.join(out, "Sensors.txt")).items()}
    c = "XYZ"[k]
    elongation = s["Max_Displacement" + c][0] - s["Min_Displacement" + c][0]
    carried = s["Support_Force" + c][0]  # the clamp's reaction: the force carried
    return (carried / area) / (elongation / a.size[k])


def plot(path, moduli):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    mean = sum(moduli.values()) / 3.0
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.bar(list(moduli), [100.0 * (v / mean - 1.0) for v in moduli.values()], color="tab:blue")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_ylabel("E_axis / mean - 1 [%]")
    ax.set_title("elastic isotropy of a cooked box (mean %.2f GPa)" % (mean / 1e9))
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    a = parse()
    os.makedirs(a.out, exist_ok=True)
    sample = a.sample
    if not sample:
        sample = os.path.join(a.out, "sample", f"box_{a.count}_s{a.seed}_{a.method}.gdd")
        gx.cook("box", sample, ["--size"] + a.size + ["--count", a.count, "--seed", a.seed,
                                                     "--method", a.method], a.threads)
    sample = os.path.abspath(sample)
    micro = gx.micro_parameters(a.micro)
    moduli = {axis: modulus(a, sample, micro, k) for k, axis in enumerate("xyz")}
    mean = sum(moduli.values()) / 3.0
    result = {"sample": sample, "young_modulus_x": moduli["x"], "young_modulus_y": moduli["y"],
              "young_modulus_z": moduli["z"], "mean": mean,
              "max_relative_difference": max(abs(v / mean - 1.0) for v in moduli.values()),
              "max_pair_difference": (max(moduli.values()) - min(moduli.values())) / mean}
    gx.write_json(os.path.join(a.out, "results.json"), result)
    plot(os.path.join(a.out, "isotropy.png"), moduli)
    for axis, v in moduli.items():
        print("E_%s = %.4f GPa" % (axis, v / 1e9))
    print("largest difference between two axes: %.2f %% of the mean" %
          (100.0 * result["max_pair_difference"]))
    if a.check and result["max_pair_difference"] > a.tolerance:
        sys.exit(1)


if __name__ == "__main__":
    main()
