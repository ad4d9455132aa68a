#!/usr/bin/python3
"""Follows docs/tutorial.md word for word: runs every ```sh block, in order, in one bash shell
(`set -e -x`), in a fresh folder that looks like the repository root to a new user (`build`
and `examples` are links to the build tree and the sources). ```text blocks are not run (the
tutorial marks them: a GUI, and the calibration tool of another issue). Then checks that the
files the tutorial says it makes exist and that the PNGs are PNGs.

  RunTutorial.py --tutorial docs/tutorial.md --source SOURCE_DIR --build BUILD_DIR --work DIR
Exit 77 (CTest SKIP_RETURN_CODE) when matplotlib or h5py, which the tutorial uses, is missing.
"""
import argparse
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys

parser = argparse.ArgumentParser()
for option in ("--tutorial", "--source", "--build", "--work"):
    parser.add_argument(option, required=True)
args = parser.parse_args()

for module in ("matplotlib", "h5py"):
    if importlib.util.find_spec(module) is None:
        print("SKIPPED: the tutorial uses the Python module '%s', which is missing" % module)
        sys.exit(77)

with open(args.tutorial, encoding="utf-8") as f:
    text = f.read()
blocks = re.findall(r"^```sh\n(.*?)^```", text, flags=re.S | re.M)
if len(blocks) < 8:
    sys.exit("FAILED: found %d sh blocks in %s" % (len(blocks), args.tutorial))

shutil.rmtree(args.work, ignore_errors=True)
os.makedirs(args.work)
os.symlink(os.path.abspath(args.build), os.path.join(args.work, "build"))
os.symlink(os.path.join(os.path.abspath(args.source), "examples"),
           os.path.join(args.work, "examples"))
script = "set -e -x\n" + "\n".join(blocks)
result = subprocess.run(["bash", "-c", script], cwd=args.work)
if result.returncode != 0:
    sys.exit("FAILED: a command of the tutorial exited with %d (the last one shown above)" %
             result.returncode)

made = ["cylinder.gdd", "cylinder.png", "faces.png", "cylinder.vtu",
        "Results-tension/results.json", "Results-tension/Tension.pvd", "Results-tension/Tension.h5",
        "Results-tension/Final_00014000.gdd", "Results-tension/load.png",
        "Results-tension/energy.png", "Results-tension/displacement.png",
        "Results-tension/force-displacement.png", "Results-tension/final.png",
        "Calibration/calibration.json", "Calibration/report.md", "Calibration/young.png",
        "Calibration/poisson.png", "Calibration/strength.png", "Results-calibrated/results.json"]
for name in made:
    path = os.path.join(args.work, name)
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        sys.exit("FAILED: the tutorial says it makes %s, which is missing or empty" % name)
    if name.endswith(".png"):
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                sys.exit("FAILED: %s is not a PNG" % name)
# The tutorial promises that the calibrated parameters give silica's E_M and nu_M back in the
# gauge section of the static tension test (--quick tolerances: 2 % on E_M, 0.005 on nu_M).
with open(os.path.join(args.work, "Results-calibrated/results.json")) as f:
    check = json.load(f)
young, poisson = check["gauge_young_modulus"], check["gauge_poisson_ratio"]
if abs(young / 72.5e9 - 1.) > 0.02 or abs(poisson - 0.17) > 0.005:
    sys.exit("FAILED: the calibrated static tension's gauge section gives E_M = %g Pa, nu_M = %g "
             "(72.5e9, 0.17)" % (young, poisson))
print("the tutorial ran as written: %d command blocks, %d files checked" % (len(blocks), len(made)))
