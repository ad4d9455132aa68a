#!/usr/bin/python3
"""Elastic isotropy of a cooked box (issue 5, item 3): E along x, y and z from three static
tension tests (AxialStatic.inp), E_a = (F / A_a) / (dL_a / L_a), F the support reaction, with L_a the box size along a
and A_a the product of the two others (the nominal size given to 'cooker box --size'; the same
convention on every axis, so the ratios do not depend on it). Writes OUT/results.json with
E_x, E_y, E_z and the largest relative difference to their mean.

  isotropy.py --granoo build/bin/granoo --sample box.gdd --size LX LY LZ --out DIR
              [--young E] [--ratio R] [--strain 1e-4]
"""
import argparse
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
p = argparse.ArgumentParser()
p.add_argument("--granoo", required=True)
p.add_argument("--sample", required=True)
p.add_argument("--size", type=float, nargs=3, required=True)
p.add_argument("--out", required=True)
p.add_argument("--young", type=float, default=269.5e9)
p.add_argument("--ratio", type=float, default=0.68)
p.add_argument("--modulus-guess", type=float, default=72.5e9, help="for a strain ~1e-4")
a = p.parse_args()
os.makedirs(a.out, exist_ok=True)
moduli = {}
for k, axis in enumerate("xyz"):
    area = a.size[(k + 1) % 3] * a.size[(k + 2) % 3]
    force = 1e-4 * a.modulus_guess * area
    out = os.path.join(a.out, axis)
    cmd = [a.granoo, "run", os.path.join(here, "AxialStatic.inp"), "--threads", "1", "--quiet",
           "-D", "sample=" + os.path.abspath(a.sample), "-D", "out=" + out, "-D", "axis=" + axis,
           "-D", "f%s=%r" % (axis, force), "-D", "young=%r" % a.young, "-D", "radius_ratio=%r" % a.ratio]
    if subprocess.run(cmd).returncode != 0:
        sys.exit("granoo failed: " + " ".join(cmd))
    with open(os.path.join(out, "Sensors.txt")) as f:
        header = f.readline().split("\t")
        row = [float(v) for v in f.readline().split("\t")]
    col = {name.split("[")[0]: i for i, name in enumerate(header)}
    c = "XYZ"[k]
    elongation = row[col["Max_Displacement" + c]] - row[col["Min_Displacement" + c]]
    # The force the sample carries: the support's reaction (an unbonded element of the loaded
    # face keeps its share, SolveStatic warns).
    carried = row[col["Support_Force" + c]]
    moduli[axis] = (carried / area) / (elongation / a.size[k])
    print("E_%s = %.6g Pa (support reaction %.6g N for a load of %.6g N)" % (
        axis, moduli[axis], -row[col["Support_Force" + c]], force))
mean = sum(moduli.values()) / 3.0
spread = max(abs(v / mean - 1.0) for v in moduli.values())
result = {"young_modulus_x": moduli["x"], "young_modulus_y": moduli["y"],
          "young_modulus_z": moduli["z"], "mean": mean, "max_relative_difference": spread,
          "max_pair_difference": (max(moduli.values()) - min(moduli.values())) / mean}
tmp = os.path.join(a.out, "results.json.tmp")
with open(tmp, "w") as f:
    json.dump(result, f, indent=2)
os.replace(tmp, os.path.join(a.out, "results.json"))
print(json.dumps(result, indent=2))
