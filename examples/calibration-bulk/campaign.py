#!/usr/bin/python3
"""Calibration II's table: the bulk of samples a user would cook gets the target properties.

For every sample of SAMPLES and material of MATERIALS: cook the sample, calibrate it with
granoo-calibrate (the gauge-section protocol, docs/decisions.md "Gauge section"), then measure
it independently with the dynamic tension test of examples/tension/Tension.inp (xMin clamped,
equal forces on xMax, Cundall damping) read on its gauge section by ComputeElasticProperties,
and compare with the targets: E_M within 1 %, nu_M within 0.005.

    /usr/bin/python3 examples/calibration-bulk/campaign.py [--work DIR] [--only NAME ...]
        [--threads T]

Resumable: a pair whose results are kept under results/ is not redone, and each step is
skipped when its output exists (DIR/<sample>.gdd, DIR/<sample>/<material>/calibration.json,
.../dynamic/results.json), so an interrupted campaign goes on where it stopped. The table is written (atomically) after every pair to
examples/calibration-bulk/results/table.md and table.csv, with each pair's calibration.json
and the dynamic test's results.json copied beside it.
"""
import argparse
import csv
import io
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import granoo_examples as ge  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

# name: (shape, cooker arguments): cylinders of radius 2.5 mm and boxes of 5 x 5 mm along X,
# L/D from 2 to 5; the 30,000-element ones last (the longest).
SAMPLES = {
    "cyl-walls-LD4-10k": ("cylinder", "--length 0.02 --radius 0.0025 --count 10000 --seed 1 "
                          "--surface walls"),
    "cyl-cut-LD3-10k": ("cylinder", "--length 0.015 --radius 0.0025 --count 10000 --seed 2"),
    "cyl-walls-LD2-5k-chi0.15": ("cylinder", "--length 0.01 --radius 0.0025 --count 5000 "
                                 "--seed 3 --surface walls --dispersion 0.15"),
    "cyl-cut-LD5-5k-chi0.35": ("cylinder", "--length 0.025 --radius 0.0025 --count 5000 "
                               "--seed 4 --dispersion 0.35"),
    "box-walls-LD4-10k": ("box", "--size 0.02 0.005 0.005 --count 10000 --seed 7 "
                          "--surface walls"),
    "box-cut-LD3-5k": ("box", "--size 0.015 0.005 0.005 --count 5000 --seed 8"),
    "cyl-cut-LD2-30k": ("cylinder", "--length 0.01 --radius 0.0025 --count 30000 --seed 5"),
    "cyl-walls-LD5-30k-chi0.35": ("cylinder", "--length 0.025 --radius 0.0025 --count 30000 "
                                  "--seed 6 --surface walls --dispersion 0.35"),
}

# name: (E [Pa], nu, rho [kg/m^3], tensile strength [Pa])
MATERIALS = {
    "silica": (72.5e9, 0.17, 2201., 50e6),          # fused silica, the thesis's material
    "soda-lime": (72e9, 0.22, 2500., 40e6),         # a soda-lime glass
    "silicon-nitride": (310e9, 0.27, 3200., 600e6),  # a ceramic
}

COLUMNS = ["sample", "material", "elements", "E_target", "nu_target", "E_calibrated",
           "nu_calibrated", "E_whole", "nu_whole", "E_dynamic", "nu_dynamic", "E_error",
           "nu_error", "met", "E_mu", "radius_ratio", "calibration_s", "dynamic_iterations"]


def count_of(arguments):
    words = arguments.split()
    return int(words[words.index("--count") + 1])


def calibrate(sample, material, out, threads):
    path = os.path.join(out, "calibration.json")
    if not os.path.exists(path):
        young, nu, rho, strength = MATERIALS[material]
        ge.run([ge.binary("granoo-calibrate"), "--sample", sample, "--young", young, "--poisson",
                nu, "--density", rho, "--strength", strength, "--out", out, "--threads",
                threads, "--quiet"], log=out + ".log")
    return read_json(path)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def dynamic_iterations(arguments):
    """The dynamic test's iterations grow with the sample's length and fall with the element
    size (the time step): 40,000 settle the 10,000-element L/D = 4 cylinder to 1e-4
    (docs/calibration.md); twice as many are run."""
    words = arguments.split()
    length = float(words[words.index("--length" if "--length" in words else "--size") + 1])
    scale = (length / 0.02) * (count_of(arguments) / 1e4) ** (1. / 3.)
    return int(math.ceil(2. * 40000 * scale / 1000.) * 1000)


def kept_pair(name, material):
    """The committed calibration.json and results.json of a finished pair, or None: a campaign
    resumes from the repository even when its work folder is gone."""
    kept = os.path.join(RESULTS, name, material)
    paths = [os.path.join(kept, "calibration.json"), os.path.join(kept, "results.json")]
    if not all(os.path.exists(p) for p in paths):
        return None
    return tuple(read_json(p) for p in paths)


def finished_rows(name, arguments):
    """The rows of a sample left out by --only whose calibration and dynamic test are done."""
    rows = []
    for material in MATERIALS:
        pair = kept_pair(name, material)
        if pair:
            rows.append(row(name, material, *pair, dynamic_iterations(arguments)))
    return rows


def dynamic(sample, arguments, cal, out, threads):
    """The dynamic tension test at a strain of about 1e-4 (dynamic_iterations)."""
    iterations = dynamic_iterations(arguments)
    path = os.path.join(out, "results.json")
    if not os.path.exists(path):
        force = 1e-4 * cal["measured"]["young_modulus"] * math.pi * 0.0025 ** 2
        defines = ge.micro_defines(cal)
        defines.update({"sample": sample, "force": force, "iterations": iterations,
                        "frames": 10 * iterations})
        ge.granoo_run(ge.TENSION_INP, out, defines, threads=threads)
    return read_json(path), iterations


def row(name, material, cal, dyn, iterations):
    young, nu = MATERIALS[material][:2]
    e_error = dyn["gauge_young_modulus"] / young - 1.
    nu_error = dyn["gauge_poisson_ratio"] - nu
    m = cal["measured"]
    return {"sample": name, "material": material, "elements": cal["elements"],
            "E_target": young, "nu_target": nu, "E_calibrated": m["young_modulus"],
            "nu_calibrated": m["poisson_ratio"], "E_whole": m["whole_length_young_modulus"],
            "nu_whole": m["whole_length_poisson_ratio"], "E_dynamic": dyn["gauge_young_modulus"],
            "nu_dynamic": dyn["gauge_poisson_ratio"], "E_error": e_error, "nu_error": nu_error,
            "met": abs(e_error) <= 0.01 and abs(nu_error) <= 0.005,
            "E_mu": cal["young_modulus"], "radius_ratio": cal["radius_ratio"],
            "calibration_s": cal["wall_time_s"], "dynamic_iterations": iterations}


def write_tables(rows):
    os.makedirs(RESULTS, exist_ok=True)
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=COLUMNS, delimiter="\t")
    writer.writeheader()
    writer.writerows(rows)
    ge.write_text(os.path.join(RESULTS, "table.csv"), text.getvalue())
    lines = ["| Sample | Material | Elements | E_M dynamic | ν_M dynamic | E_M whole length | "
             "ν_M whole length | Calibration | Met |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %d | %.2f GPa (%+.2f %%) | %.4f (%+.4f) | %.2f GPa | %.4f | "
                     "%.0f s | %s |" % (
                         r["sample"], r["material"], r["elements"], r["E_dynamic"] / 1e9,
                         100. * r["E_error"], r["nu_dynamic"], r["nu_error"], r["E_whole"] / 1e9,
                         r["nu_whole"], r["calibration_s"], "yes" if r["met"] else "**no**"))
    ge.write_text(os.path.join(RESULTS, "table.md"), "\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--work", default="calibration-bulk")
    parser.add_argument("--only", nargs="*", help="sample names to run (default: all); the "
                        "table keeps the finished rows of the others")
    parser.add_argument("--threads", type=int, default=2)
    a = parser.parse_args()
    os.makedirs(a.work, exist_ok=True)
    rows = []
    for name, (shape, arguments) in SAMPLES.items():
        if a.only and name not in a.only:
            rows += finished_rows(name, arguments)
            continue
        sample = os.path.join(os.path.abspath(a.work), name + ".gdd")
        for material in MATERIALS:
            pair = kept_pair(name, material)
            if pair:
                rows.append(row(name, material, *pair, dynamic_iterations(arguments)))
                continue
            ge.cook(shape, sample, arguments.split(), threads=a.threads)
            out = os.path.join(os.path.abspath(a.work), name, material)
            cal = calibrate(sample, material, out, a.threads)
            dyn, iterations = dynamic(sample, arguments, cal, os.path.join(out, "dynamic"),
                                      a.threads)
            rows.append(row(name, material, cal, dyn, iterations))
            kept = os.path.join(RESULTS, name, material)
            os.makedirs(kept, exist_ok=True)
            shutil.copy(os.path.join(out, "calibration.json"), kept)
            shutil.copy(os.path.join(out, "dynamic", "results.json"), kept)
            write_tables(rows)
            print("%s / %s: E_M %+.3f %%, nu_M %+.4f" % (
                name, material, 100. * rows[-1]["E_error"], rows[-1]["nu_error"]), flush=True)


if __name__ == "__main__":
    main()
