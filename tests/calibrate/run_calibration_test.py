#!/usr/bin/python3
"""End-to-end tests of granoo-calibrate and SolveStatic (tests/calibrate/CMakeLists.txt).

  run_calibration_test.py STEP --granoo G --cooker C --calibrate K --examples DIR --work W

roundtrip: cook a 1500-element cylinder (L/D = 4, wall surfaces, seed 3); measure E_M, nu_M of its
  gauge section (TensionStatic.inp, xMax pulled through a rigid plate; granoo-calibrate moves
  both faces on frictionless plates: at L/D = 4 the gauge section does not see the difference,
  docs/decisions.md "Gauge section") and sigma_Mf (TensionFailureStatic.inp, peak reaction / (pi R0^2), eq 3.26) with chosen micro
  parameters through the granoo runner and the SolveStatic plugin; give them as targets to
  granoo-calibrate --quick and require the chosen micro parameters back within 2%, and its
  measured E_M, nu_M, sigma_Mf on the targets (1%, 0.001, 1%), its crack started between the
  grips (x/L0 in [0.25, 0.75]).
validation: the micro parameters of roundtrip on two other seeds (same size): over the whole
  length (eqs 3.11-3.12, in the same test on the calibration sample) E_M within 8%, nu_M within
  0.015 (absolute), sigma_Mf within 25% of the calibration sample's: the thesis's bands for 10,000 elements (3%, 2.5%, 10%) widened by
  sqrt(10000 / 1500) = 2.6, as a spread over seeds falls with the element count
  (docs/calibration.md gives the spread at both sizes). The gauge section reads the middle of
  the sample only: over six seeds at 1500 elements (3 to 8) its nu_M has a standard deviation
  of 0.0094 against 0.0040 over the whole length, so its band is 0.03 (3.2 deviations; E_M:
  3.4 %, band 8 %).
static_vs_dynamic: a stubby 600-element cylinder (L/D = 1.2), whose slowest mode decays fast:
  E_M and nu_M of TensionStatic.inp (static) and TensionPlate.inp (the same test by dynamic
  relaxation, 40,000 steps, ApplyBoundaryCondition imposing X only) agree within 2e-3 relative
  and 2e-3 absolute, on the whole length and on the gauge section.
unreachable: a Poisson's ratio of 0.45, beyond what beams reach on a packing: granoo-calibrate
  exits non-zero and names the range it reached.
missed: a target nu_M midway between the first two points of roundtrip's sweep, with no
  refinement run allowed (--refinements 0): the sweep cannot reach it, so granoo-calibrate
  writes its files, marks calibration.json "converged": false, prints the miss with the reached
  value (the nearer sweep point, bit-identical: the same runs) and the wanted one, and exits 3.
dynamic_gauge: the micro parameters of roundtrip on its sample in the dynamic tension test of
  examples/tension (Tension.inp: xMin clamped, equal forces on xMax, Cundall damping): its
  gauge-section E_M and nu_M agree with those granoo-calibrate reported within 0.5 % and 0.003.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CHOSEN = {"young": 1.5e11, "ratio": 0.55, "strength": 2.0e8}


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode != 0:
        sys.exit("command failed with exit code %d" % p.returncode)
    return p.stdout


def results(path):
    with open(os.path.join(path, "results.json")) as f:
        return json.load(f)


failures = []


def check(name, value, reference, tolerance, relative=True):
    error = abs(value / reference - 1.0) if relative else abs(value - reference)
    ok = error <= tolerance
    print("%-40s %-14.6g reference %-14.6g error %.3g (tolerance %g%s) %s" % (
        name, value, reference, error, tolerance, " rel" if relative else " abs",
        "ok" if ok else "FAIL"))
    if not ok:
        failures.append(name)


LENGTH = 0.02  # of the cylinders (L/D = 4), wall surfaces as in the calibration campaign


def cook(a, name, count, seed, length=LENGTH):
    path = os.path.join(a.work, name + ".gdd")
    if not os.path.exists(path):
        run([a.cooker, "cylinder", "--length", str(length), "--radius", "0.0025", "--count",
             str(count), "--seed", str(seed), "--surface", "walls", "--threads", "2", "--out",
             path])
    return path


def forward(a, sample, tag, micro):
    """E_M, nu_M, sigma_Mf of a sample with micro parameters, through the granoo runner. The
    elastic test is run at a strain of 1e-4 like granoo-calibrate's: the measured nu_M depends
    on the load level, see docs/calibration.md."""
    defines = ["-D", "sample=" + sample, "-D", "young=%r" % micro["young"], "-D",
               "radius_ratio=%r" % micro["ratio"]]
    out = os.path.join(a.work, tag + "-elastic")
    run([a.granoo, "run", os.path.join(a.examples, "tension", "TensionStatic.inp"),
         "--threads", "1", "-D", "out=" + out, "-D", "elongation=%r" % (1e-4 * LENGTH)] + defines)
    elastic = results(out)
    young, poisson = elastic["gauge_young_modulus"], elastic["gauge_poisson_ratio"]
    out = os.path.join(a.work, tag + "-failure")
    run([a.granoo, "run", os.path.join(a.examples, "tension", "TensionFailureStatic.inp"),
         "--threads", "1", "-D", "out=" + out, "-D", "failure_stress=%r" % micro["strength"]] + defines)
    failure = results(out)
    if failure["static_failed"] != "yes":
        sys.exit("the rupture test did not break the sample")
    sigma = failure["static_peak_measure"] / (math.pi * elastic["R0"] ** 2)  # eq 3.26
    return young, poisson, sigma, elastic


def roundtrip(a):
    sample = cook(a, "seed3", 1500, 3)
    young, poisson, strength, _ = forward(a, sample, "forward", CHOSEN)
    out = os.path.join(a.work, "calibration")
    run([a.calibrate, "--sample", sample, "--young", repr(young), "--poisson", repr(poisson),
         "--density", "2201", "--strength", repr(strength), "--out", out, "--threads", "2",
         "--quick"])
    with open(os.path.join(out, "calibration.json")) as f:
        cal = json.load(f)
    check("E_mu recovered", cal["young_modulus"], CHOSEN["young"], 0.02)
    check("r~_mu recovered", cal["radius_ratio"], CHOSEN["ratio"], 0.02)
    check("sigma_mu_f recovered", cal["failure_stress"], CHOSEN["strength"], 0.02)
    check("E_M on target", cal["measured"]["young_modulus"], young, 0.01)
    check("nu_M on target", cal["measured"]["poisson_ratio"], poisson, 0.001, relative=False)
    check("sigma_Mf on target", cal["measured"]["failure_stress"], strength, 0.01)
    # The grips (the outer quarters) do not break: the crack starts in the gauge section.
    start = cal["measured"]["crack_start"]
    print("crack started at x/L0 = %g" % start)
    if not 0.25 <= start <= 0.75:
        failures.append("crack outside the gauge section")
    for name in ("report.md", "beams.xml", "parameters.txt", "runs.csv"):
        if not os.path.exists(os.path.join(out, name)):
            failures.append("missing " + name)


def validation(a):
    with open(os.path.join(a.work, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    micro = {"young": cal["young_modulus"], "ratio": cal["radius_ratio"],
             "strength": cal["failure_stress"]}
    reference = cal["measured"]
    # The whole length depends on the supports (docs/decisions.md, "Gauge section"): its
    # reference is the calibration sample in the same test as the other seeds.
    _, _, _, whole3 = forward(a, os.path.join(a.work, "seed3.gdd"), "seed3", micro)
    for seed in (4, 5):
        sample = cook(a, "seed%d" % seed, 1500, seed)
        young, poisson, strength, whole = forward(a, sample, "seed%d" % seed, micro)
        check("seed %d gauge E_M" % seed, young, reference["young_modulus"], 0.08)
        check("seed %d gauge nu_M" % seed, poisson, reference["poisson_ratio"], 0.03,
              relative=False)
        check("seed %d whole-length E_M" % seed, whole["young_modulus"], whole3["young_modulus"],
              0.08)
        check("seed %d whole-length nu_M" % seed, whole["poisson_ratio"], whole3["poisson_ratio"],
              0.015, relative=False)
        check("seed %d sigma_Mf" % seed, strength, reference["failure_stress"], 0.25)


def static_vs_dynamic(a):
    sample = cook(a, "stubby", 600, 2, length=0.006)
    defines = ["-D", "sample=" + sample, "--threads", "1"]
    static = os.path.join(a.work, "stubby-static")
    dynamic = os.path.join(a.work, "stubby-dynamic")
    elongation = "elongation=%r" % (1e-4 * 0.006)
    run([a.granoo, "run", os.path.join(a.examples, "tension", "TensionStatic.inp"), "-D",
         "out=" + static, "-D", elongation] + defines)
    run([a.granoo, "run", os.path.join(HERE, "TensionPlate.inp"), "-D", "out=" + dynamic, "-D",
         elongation, "--quiet"] + defines)
    s, d = results(static), results(dynamic)
    check("E_M static vs dynamic", s["young_modulus"], d["young_modulus"], 2e-3)
    check("nu_M static vs dynamic", s["poisson_ratio"], d["poisson_ratio"], 2e-3, relative=False)
    check("gauge E_M static vs dynamic", s["gauge_young_modulus"], d["gauge_young_modulus"], 2e-3)
    check("gauge nu_M static vs dynamic", s["gauge_poisson_ratio"], d["gauge_poisson_ratio"], 2e-3,
          relative=False)


def unreachable(a):
    p = subprocess.run([a.calibrate, "--sample", os.path.join(a.work, "seed3.gdd"), "--young",
                        "72.5e9", "--poisson", "0.45", "--density", "2201", "--strength", "50e6",
                        "--out", os.path.join(a.work, "unreachable"), "--quick", "--quiet"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode == 0 or "outside the range [" not in p.stdout:
        failures.append("an unreachable Poisson's ratio is not refused with its range")


def missed(a):
    with open(os.path.join(a.work, "calibration", "calibration.json")) as f:
        targets = json.load(f)["targets"]
    with open(os.path.join(a.work, "calibration", "runs.csv")) as f:
        sweep = [r for r in csv.DictReader(f) if r["step"] == "poisson"][:2]
    nus = [float(r["poisson_ratio_M"]) for r in sweep]
    target = 0.5 * (nus[0] + nus[1])
    out = os.path.join(a.work, "missed")
    p = subprocess.run([a.calibrate, "--sample", os.path.join(a.work, "seed3.gdd"), "--young",
                        repr(targets["young_modulus"]), "--poisson", repr(target), "--density",
                        "2201", "--strength", repr(targets["failure_stress"]), "--out", out,
                        "--quick", "--quiet", "--threads", "2", "--refinements", "0"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode != 3 or "the poisson step missed its tolerance: nu_M = " not in p.stdout:
        failures.append("a missed nu_M tolerance does not exit 3 with the miss")
    with open(os.path.join(out, "calibration.json")) as f:
        cal = json.load(f)
    misses = cal["misses"]
    if cal["converged"] or [m["quantity"] for m in misses] != ["nu_M"]:
        failures.append("calibration.json does not record the nu_M miss alone")
        return
    reached = misses[0]["reached"]
    print("target %.6g, sweep %s, reached %.6g" % (target, nus, reached))
    if min(abs(reached - nu) for nu in nus) > 1e-12 or abs(reached - target) <= 5e-4:
        failures.append("the reported nu_M is not the nearer sweep point")
    check("wanted nu_M reported", misses[0]["wanted"], target, 1e-12)


def dynamic_gauge(a):
    with open(os.path.join(a.work, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    out = os.path.join(a.work, "dynamic-gauge")
    # A strain of about 1e-4: F = 1e-4 E_M pi R0^2 with R0 ~ 2.4 mm.
    force = 1e-4 * cal["measured"]["young_modulus"] * math.pi * 0.0024 ** 2
    run([a.granoo, "run", os.path.join(a.examples, "tension", "Tension.inp"), "--threads", "2",
         "--quiet", "-D", "sample=" + os.path.join(a.work, "seed3.gdd"), "-D", "out=" + out,
         "-D", "young=%r" % cal["young_modulus"], "-D", "radius_ratio=%r" % cal["radius_ratio"],
         "-D", "density=%r" % cal["density"], "-D", "force=%r" % force, "-D",
         "iterations=20000", "-D", "frames=100000"])
    d = results(out)
    check("dynamic gauge E_M vs calibrated", d["gauge_young_modulus"],
          cal["measured"]["young_modulus"], 5e-3)
    check("dynamic gauge nu_M vs calibrated", d["gauge_poisson_ratio"],
          cal["measured"]["poisson_ratio"], 3e-3, relative=False)


parser = argparse.ArgumentParser()
parser.add_argument("step", choices=["roundtrip", "validation", "static_vs_dynamic",
                                     "unreachable", "missed", "dynamic_gauge"])
for option in ("--granoo", "--cooker", "--calibrate", "--examples", "--work"):
    parser.add_argument(option, required=True)
args = parser.parse_args()
os.makedirs(args.work, exist_ok=True)
globals()[args.step](args)
if failures:
    sys.exit("FAILED: " + ", ".join(failures))
print("all checks passed")
