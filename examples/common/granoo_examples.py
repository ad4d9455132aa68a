"""Shared helpers of the calibration examples (examples/dynamics, fracture, quasistatic,
inertia, compaction-counterstudy, speed-vs-error): locating the binaries, the micro parameters,
running granoo and cooker, reading Sensors.txt and sample files, the sample's own elastic
properties (static tension, examples/quasistatic/Static.inp), the equivalent continuum, the
spectral peak of a signal and atomic JSON output.

Run the scripts with /usr/bin/python3 (numpy, matplotlib). The binaries are looked up in
$GRANOO_BUILD_DIR/bin, else <repository>/build/bin.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(EXAMPLES)
MICRO_FILE = os.path.join(EXAMPLES, "micro-parameters.json")
TENSION_INP = os.path.join(EXAMPLES, "tension", "Tension.inp")
STATIC_INP = os.path.join(EXAMPLES, "quasistatic", "Static.inp")


def binary(name):
    build = os.environ.get("GRANOO_BUILD_DIR", os.path.join(ROOT, "build"))
    path = os.path.join(build, "bin", name)
    if not os.access(path, os.X_OK):
        sys.exit(f"error: {path} not found; build GranOO first (scripts/build.sh) or set "
                 "GRANOO_BUILD_DIR to a build directory")
    return path


def micro_parameters(path=MICRO_FILE):
    """The micro parameters of examples/micro-parameters.json (or another file with the same
    keys, e.g. granoo-calibrate's calibration.json)."""
    with open(path) as f:
        values = json.load(f)
    keys = ("young_modulus", "poisson_ratio", "radius_ratio", "density")
    missing = [k for k in keys if k not in values]
    if missing:
        sys.exit(f"error: {path} lacks {', '.join(missing)}")
    return values


def micro_defines(micro, failure=False):
    """The -D parameters of the examples' .inp files for a set of micro parameters."""
    d = {"young": micro["young_modulus"], "poisson": micro["poisson_ratio"],
         "radius_ratio": micro["radius_ratio"], "density": micro["density"]}
    if failure:
        d["failure_stress"] = micro["failure_stress"]
    return d


def run(command, log=None):
    """Runs a command (niced), returns its wall time; exits with its output on failure."""
    start = time.monotonic()
    result = subprocess.run(["nice", "-n", "10"] + [str(c) for c in command],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.monotonic() - start
    if log:
        with open(log, "w") as f:
            f.write(result.stdout)
    if result.returncode != 0:
        sys.exit(f"error: {' '.join(map(str, command))} failed ({result.returncode}):\n"
                 + result.stdout[-3000:])
    return wall


def plot_sensors(sensors, x, columns, png, title):
    """The product's plot tool, granoo-plot, on a Sensors.txt: columns against x into png."""
    run(["/usr/bin/python3", binary("granoo-plot"), sensors, "--x", x, "--y", *columns,
         "--out", png, "--title", title])


def granoo_run(inp, out, defines, threads=1):
    """granoo run INP -D out=OUT -D k=v ... --threads T --quiet; returns (results, wall)."""
    command = [binary("granoo"), "run", inp, "-D", f"out={out}"]
    for k, v in defines.items():
        command += ["-D", f"{k}={v}"]
    command += ["--threads", str(threads), "--quiet"]
    os.makedirs(out, exist_ok=True)
    wall = run(command, log=os.path.join(out, "granoo.log"))
    with open(os.path.join(out, "results.json")) as f:
        return json.load(f), wall


def cook(shape, out, args, threads=1):
    """cooker SHAPE ARGS --out OUT unless OUT exists; returns the metrics (--json)."""
    metrics_file = out + ".json"
    if os.path.exists(out) and os.path.exists(metrics_file):
        with open(metrics_file) as f:
            return json.load(f)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    command = [binary("cooker")] + shape.split() + [str(a) for a in args] + [
        "--threads", str(threads), "--json", "--out", out]
    result = subprocess.run(["nice", "-n", "10"] + command, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit(f"error: {' '.join(command)} failed:\n{result.stderr[-3000:]}")
    metrics = json.loads(result.stdout)
    write_json(metrics_file, metrics)
    return metrics


def read_sensors(path):
    """Sensors.txt as {column name: numpy array} (names as in the header, units included)."""
    with open(path) as f:
        header = f.readline().rstrip("\n").split("\t")
        rows = np.loadtxt(f, delimiter="\t", ndmin=2)
    return {name: rows[:, k] for k, name in enumerate(header)}


def dump(sample, bonds=False):
    """granoo dump SAMPLE [--bonds] --csv as a list of dicts (numbers as float where they are)."""
    command = [binary("granoo"), "dump", sample, "--csv"] + (["--bonds"] if bonds else [])
    text = subprocess.run(command, stdout=subprocess.PIPE, check=True, text=True).stdout
    rows = list(csv.DictReader(text.splitlines()))
    for row in rows:
        for k, v in row.items():
            try:
                row[k] = float(v)
            except ValueError:
                pass
    return rows


# The calibration campaign's samples have wall surfaces: a cylinder's E_M converges with the
# element count (10,000 -> 30,000 elements: +1.1%, against +4.3% for a cut surface, whose outer
# half-grains carry almost nothing), it is closer to beam theory in bending and torsion, and a
# box in bending breaks in its span instead of at the cut end faces (docs/calibration.md).
SURFACE = "walls"


def cook_cylinder(sample, length, radius, count, seed, threads=1):
    """cooker cylinder with the campaign's surface (SURFACE); returns the metrics."""
    return cook("cylinder", sample, ["--length", length, "--radius", radius, "--count", count,
                                     "--seed", seed, "--surface", SURFACE], threads)


def cook_box(sample, size, count, seed, threads=1):
    """cooker box (size: LX, LY, LZ) with the campaign's surface (SURFACE)."""
    return cook("box", sample, ["--size"] + list(size) + ["--count", count, "--seed", seed,
                                                        "--surface", SURFACE], threads)


def cylinder_sample(a, out):
    """The absolute path of the run's cylinder: a.sample if given, else one cooked in
    OUT/sample from a.length, a.radius, a.count, a.seed (a.threads threads)."""
    sample = a.sample
    if not sample:
        sample = os.path.join(out, "sample", f"cylinder_{a.count}_s{a.seed}.gdd")
        cook_cylinder(sample, a.length, a.radius, a.count, a.seed, a.threads)
    return os.path.abspath(sample)


def face_distance(rows):
    """Distance along x between the centroids of the xMin and xMax face sets, from the rows of
    dump(sample): the length d that the examples use in the beam formulas."""
    x = {s: sum(r["x"] for r in rows if s in str(r["sets"]).split(";")) /
         sum(1 for r in rows if s in str(r["sets"]).split(";")) for s in ("xMin", "xMax")}
    return x["xMax"] - x["xMin"]


def sample_info(sample):
    text = subprocess.run([binary("granoo"), "info", sample, "--json"], stdout=subprocess.PIPE,
                          check=True, text=True).stdout
    return json.loads(text)


def elastic_properties(sample, out, micro, threads=1):
    """E_M, nu_M, L0, R0 of a cylinder (axis X, sets xMin xMax radius) in tension, thesis eqs
    3.8-3.12: examples/quasistatic/Static.inp, xMin clamped, a force on xMax giving a strain of
    ~1e-4, the equilibrium solved exactly by SolveStatic (dynamic relaxation, as in
    examples/tension/Tension.inp, leaves nu_M drifting by a few % on a compacted sample)."""
    radius = sample_info(sample)["equivalent"]["radius"]
    defines = micro_defines(micro)
    defines.update(sample=sample, fx=1e-4 * 1e11 * math.pi * radius ** 2, fy=0)
    results, _ = granoo_run(STATIC_INP, out, defines, threads)
    return results


def elastic_properties_if_supported(sample, out, micro, threads=1):
    """elastic_properties, or None when the loaded face holds an element with no bond (a
    rattler of the packing: SolveStatic refuses a loaded cluster without support, and the
    dynamic relaxation would lose its share of the load). The studies over seeds replace such
    samples by the next seed and say so."""
    try:
        return elastic_properties(sample, out, micro, threads)
    except SystemExit as failure:
        if "has no support" in str(failure):
            return None
        raise


def continuum_density(sample, micro_density, length, radius):
    """Density of the equivalent continuum, total mass / equivalent volume (thesis eq 3.14 read
    backwards): rho_mu * sum(4/3 pi r^3) / (pi R^2 L)."""
    volume = sum(4. / 3. * math.pi * row["radius"] ** 3 for row in dump(sample))
    return micro_density * volume / (math.pi * radius ** 2 * length)


def spectral_peak(signal, dt, fmin=0.):
    """Frequency [Hz] of the highest peak above fmin of the spectrum of a uniformly sampled
    signal: mean removed, Hann window, zero padded 16 x (FFT), then a parabola through the
    logarithms of the three highest bins (Gaussian interpolation of the peak)."""
    x = np.asarray(signal, dtype=float)
    x = (x - x.mean()) * np.hanning(len(x))
    n = 16 * len(x)
    spectrum = np.abs(np.fft.rfft(x, n))
    freqs = np.fft.rfftfreq(n, dt)
    spectrum[freqs <= fmin] = 0.
    spectrum[0] = 0.
    k = int(np.argmax(spectrum))
    a, b, c = np.log(spectrum[k - 1:k + 2] + 1e-300)
    delta = 0.5 * (a - c) / (a - 2. * b + c)
    return (k + delta) * (freqs[1] - freqs[0]), freqs, spectrum


def write_text(path, text):
    """Writes a file atomically (temporary file in the same directory, then rename)."""
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def write_json(path, data):
    """Writes JSON atomically."""
    write_text(path, json.dumps(data, indent=2, sort_keys=True) + "\n")


def relative_error(measured, reference):
    return (measured - reference) / reference
