#!/usr/bin/python3
"""The figures of one granoo-lapping run (thesis Figs 4.15-4.20, 4.28-4.31), lengths in um and
times in us: python3 plot_lapping.py DIR writes DIR/broken_bonds.png, surface.png,
histogram.png, c90.png, top_wall.png, wall_force.png and roughness.png."""
import csv
import json
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_lapping.py: matplotlib is missing (Debian: apt-get install python3-matplotlib)")

UM, US = 1e6, 1e6


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f, delimiter="\t"))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path + ".tmp.png", dpi=110)
    plt.close(fig)
    os.replace(path + ".tmp.png", path)


def main(d):
    res = json.load(open(os.path.join(d, "results.json")))
    s = table(os.path.join(d, "Sensors.txt"))
    dmg = table(os.path.join(d, "Damage.txt"))
    t = [x * US for x in s["Time[s]"]]

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, s["Global_BrokenBonds[-]"], color="C3")
    ax.set(xlabel="time [us]", ylabel="broken beams", title="Micro-cracks against time (Fig 4.15)")
    save(fig, os.path.join(d, "broken_bonds.png"))

    surf = table(os.path.join(d, "FinalSurface.txt"))
    xs = sorted(set(surf["PositionX[m]"]))
    zs = sorted(set(surf["PositionZ[m]"]))
    grid = [[math.nan] * len(xs) for _ in zs]
    for x, z, h in zip(surf["PositionX[m]"], surf["PositionZ[m]"], surf["Height[m]"]):
        grid[zs.index(z)][xs.index(x)] = h * UM
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    m = ax.pcolormesh([x * UM for x in xs], [z * UM for z in zs], grid, shading="nearest",
                      cmap="viridis")
    fig.colorbar(m, ax=ax, label="height of the abraded surface [um]")
    ax.set(xlabel="X [um]", ylabel="Z [um]", aspect="equal",
           title=f"Abraded surface at the end: rms {res['rms'] * UM:.2f} um, "
                 f"pv {res['pv'] * UM:.1f} um (Fig 4.16)")
    ax.title.set_fontsize(9)
    save(fig, os.path.join(d, "surface.png"))

    cracks = table(os.path.join(d, "FinalCracks.txt"))
    depths = [x * UM for x in cracks["Depth[m]"]]
    fig, ax = plt.subplots(figsize=(6, 4))
    width = 2.5
    if depths:
        bins = [width * k for k in range(int(max(depths) / width) + 2)]
        ax.hist(depths, bins=bins, color="0.7", edgecolor="k", label=f"{len(depths)} cracks")
        a, b = res["amplitude"], res["decay"]
        if a and b:
            xx = [0.05 * k * bins[-1] for k in range(21)]
            ax.plot(xx, [a * math.exp(-b / UM * x) for x in xx], "C0",
                    label=f"least squares: a = {a:.1f}, b = {b / UM:.3f} /um")
        bl = res["decay_likelihood"]
        if bl:
            n = len(depths)
            xx = [0.05 * k * bins[-1] for k in range(21)]
            ax.plot(xx, [n * 2 * math.sinh(bl / UM * width / 2) * math.exp(-bl / UM * x) for x in xx],
                    "C1--", label=f"maximum likelihood: b = {bl / UM:.3f} /um")
        if res["c90_final"]:
            ax.axvline(res["c90_final"] * UM, color="C3", ls=":",
                       label=f"c90 = {res['c90_final'] * UM:.1f} um")
    else:
        ax.text(0.5, 0.5, "no cracks in the block", ha="center", transform=ax.transAxes)
    ax.set(xlabel="depth below the abraded surface [um]", ylabel="cracks per 2.5 um bin",
           title="Subsurface damage at the end (Fig 4.17)")
    if depths:
        ax.legend(fontsize=8)
    save(fig, os.path.join(d, "histogram.png"))

    fig, ax = plt.subplots(figsize=(6, 3.5))
    td = [x * US for x in dmg["Time[s]"]]
    ax.plot(td, [x * UM for x in dmg["C90[m]"]], "o-", ms=3, label="least squares")
    ax.plot(td, [x * UM for x in dmg["C90Likelihood[m]"]], "s--", ms=3, label="maximum likelihood")
    if res["c90"]:
        ax.axhline(res["c90"] * UM, color="k", lw=0.8,
                   label=f"stabilised {res['c90'] * UM:.1f} um (last 30 %)")
    ax.set(xlabel="time [us]", ylabel="c90 [um]", title="c90 against time (Fig 4.18)")
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "c90.png"))

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, [y * UM for y in s["TopWall_DisplacementY[m]"]], color="C2")
    for key in ("wall_stage_start", "wall_stage_end"):
        if res[key]:
            ax.axvline(res[key] * US, color="0.5", ls=":")
    ax.set(xlabel="time [us]", ylabel="top wall displacement [um]",
           title="Top-wall altitude (Fig 4.19)")
    save(fig, os.path.join(d, "top_wall.png"))

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, [f * 1e3 for f in s["TopWall_ForceY[N]"]], color="C0", lw=0.8)
    ax.axhline(res["preload_force"] * 1e3, color="k", ls="--", lw=0.8, label="preload")
    for start, end, force, damaging in res["peak_list"]:
        ax.axvspan(start * US, end * US, color="C3" if damaging else "C2", alpha=0.2, lw=0)
    ax.set(xlabel="time [us]", ylabel="force on the top wall [mN]",
           title="Normal force on the top wall (Fig 4.20): peaks green (quiet), red (breaking)")
    ax.title.set_fontsize(9)
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "wall_force.png"))

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(td, [x * UM for x in dmg["Rms[m]"]], label="rms")
    ax.plot(td, [x * UM for x in dmg["Pv[m]"]], label="pv")
    ax.set(xlabel="time [us]", ylabel="roughness [um]",
           title="Roughness of the abraded surface (Figs 4.28-4.31)")
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "roughness.png"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
