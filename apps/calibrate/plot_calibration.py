#!/usr/bin/python3
"""Plots of a granoo-calibrate run (DIR/runs.csv, DIR/calibration.json) as PNG in DIR:
young.png (E_M against E_mu), poisson.png (nu_M against r~_mu), strength.png (sigma_Mf against
sigma_mu_f), with the targets and the calibrated points."""
import csv
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
cal = json.load(open(os.path.join(out, "calibration.json")))
targets = cal["targets"]


def column(step, key):
    return [float(r[key]) for r in runs if r["step"] == step]


def plot(name, step, x, y, xlabel, ylabel, target, chosen, xscale=1.0, yscale=1.0):
    xs, ys = column(step, x), column(step, y)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    order = sorted(range(len(xs)), key=lambda i: xs[i])
    ax.plot([xs[i] / xscale for i in order], [ys[i] / yscale for i in order], "o-",
            label="runs")
    ax.axhline(target / yscale, color="grey", ls="--", label="target")
    ax.plot([chosen / xscale], [target / yscale], "r*", ms=14, label="calibrated")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)


plot("poisson", "poisson", "radius_ratio", "poisson_ratio_M", "r~_mu (eq 3.5)", "nu_M (gauge section)",
     targets["poisson_ratio"], cal["radius_ratio"])
plot("young", "young", "young_modulus_mu", "young_modulus_M", "E_mu [GPa]", "E_M [GPa] (gauge section)",
     targets["young_modulus"], cal["young_modulus"], 1e9, 1e9)
plot("strength", "strength", "failure_stress_mu", "failure_stress_M", "sigma_mu_f [MPa]",
     "sigma_Mf [MPa] (eq 3.27)", targets["failure_stress"], cal["failure_stress"], 1e6, 1e6)
