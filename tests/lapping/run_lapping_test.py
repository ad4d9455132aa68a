#!/usr/bin/python3
"""granoo-lapping end to end on a reduced scene (CTest). Steps:

block:          cooks the reduced block (75 um, mean radius 4.7 um: about 600 elements) and
                checks its counts and periodicity against the command's output.
scene:          runs the reduced scene (the reference run's parameters, 120 us, a time step of
                half the per-interaction bound) through the whole pipeline and checks what must
                hold whatever the seed: micro-cracks found in the block, between its abraded
                surface and its top wall; no element lost but the wear that left the cell; the
                abrasives' X displacement equal to the tool's at every row (semi-free: X with
                the tool, eq 4.17's speed); the maximum-likelihood c90 finite (the least-
                squares fit needs 10 cracks); the force peaks; the figures drawn.
bad_arguments:  negative sizes, a concentration that does not fit one abrasive layer, a block
                that is not periodic, an unknown option, a block too large for the memory: each a
                clear error and exit status 1.
campaign:       a two-run campaign of very short runs, resumed: the finished runs are not
                redone and the tables list them.
restart:        a run continued from its last checkpoint ends as the uninterrupted run.
campaign_restart: the same campaign stopped by SIGTERM and run again: the stopped runs continue
                from their checkpoints (a damaged one fails its run, named) and every run ends
                as in the uninterrupted campaign.
"""
import argparse
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

failures = []


def run(cmd, expect=0):
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout)
    if p.returncode != expect:
        sys.exit("exit status %d, expected %d" % (p.returncode, expect))
    return p.stdout


def check(name, ok, detail=""):
    print("%-70s %s %s" % (name, "ok" if ok else "FAIL", detail))
    if not ok:
        failures.append(name)


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f, delimiter="\t"))
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(rows[0])}


def block_path(a):
    return os.path.join(a.work, "block.gdd")


def block(a):
    os.makedirs(a.work, exist_ok=True)
    out = run([a.lapping, "block", "--size", "75e-6", "--threads", "2", "--out", block_path(a)])
    info = json.loads(run([a.granoo, "info", block_path(a), "--json"]))
    check("the block's element count is printed", "%d elements" % info["elements"] in out)
    check("about 600 elements", 500 <= info["elements"] <= 700, str(info["elements"]))
    check("periodic along x and z", info["periodic"]["axes"] == "xz", str(info["periodic"]))
    check("the sets of a lapping block", all(k in info["sets"] for k in
                                             ("Silica", "Block", "Wear", "TopWall")), str(info["sets"]))


def scene(a):
    out = os.path.join(a.work, "scene")
    run([a.lapping, "run", "--block", block_path(a), "--duration", "1.2e-4", "--time-step-ratio",
         "0.5", "--seed", "1", "--threads", "2", "--out", out])
    r = json.load(open(os.path.join(out, "results.json")))
    s = table(os.path.join(out, "Sensors.txt"))
    cracks = table(os.path.join(out, "FinalCracks.txt"))
    final = table(os.path.join(out, "FinalDamage.txt"))
    for key in ("c90", "decay", "amplitude", "cracks", "rms", "pv", "peak_force", "preload_force",
                "top_wall_drop", "elements", "steps", "seconds"):
        check("results.json has %s" % key, key in r, str(r.get(key)))
    n = len(cracks["Depth[m]"])
    check("micro-cracks remain in the block", n >= 1 and r["cracks"] == n, "%d" % n)
    top = max(s["TopWall_DisplacementY[m]"][-1], 0.)  # the wall only descends
    scene_top = json.loads(run([a.granoo, "info", os.path.join(out, "scene.gdd"), "--json"]))
    ymax = scene_top["bounding_box"]["max"][1] + top
    check("every crack lies above the abraded surface and below the top wall",
          all(d >= 0. for d in cracks["Depth[m]"]) and
          all(y < ymax for y in cracks["PositionY[m]"]) and final["Clipped[-]"][-1] <= 0.1 * n)
    silica = s["Silica_Elements[-]"]
    removed = r["wear_removed"] or 0
    check("no element lost but the wear that left the cell", silica[-1] + removed == silica[0],
          "%g + %g vs %g" % (silica[-1], removed, silica[0]))
    speed = r["parameters"]["tool_speed"]
    worst = max(abs(x - speed * t) for x, t in zip(s["Abrasive_DisplacementX[m]"], s["Time[s]"]))
    check("the abrasives move along X with the tool (semi-free)", worst <= 1e-9 * speed * s["Time[s]"][-1],
          "worst %.3g m" % worst)
    # 120 us leave a handful of cracks (4 to 6 over three seeds): enough for the maximum-
    # likelihood decay, not for the least-squares fit of a histogram (10 cracks at least),
    # whose c90 is then null; both are finite on the full runs.
    for key in ("c90_likelihood", "decay_likelihood", "c90_empirical"):
        check("%s is finite" % key, isinstance(r[key], float) and r[key] > 0., str(r[key]))
    check("c90 from the fit, or null below 10 cracks",
          (r["c90_final"] is None) == (n < 10) and (n < 10 or r["c90_final"] > 0.), str(r["c90_final"]))
    check("the force peaks exceed the preload 100 times", r["peak_force"] > 100 * r["preload_force"],
          "%.3g / %.3g" % (r["peak_force"], r["preload_force"]))
    check("the HDF5 file (final state and sensors) written",
          os.path.getsize(os.path.join(out, "Lapping.h5")) > 10000)
    for png in ("histogram", "c90", "wall_force", "top_wall", "surface", "broken_bonds", "roughness",
                "scene", "final"):
        check("figure %s.png drawn" % png, os.path.getsize(os.path.join(out, png + ".png")) > 1000)


def bad_arguments(a):
    cases = [
        ([a.lapping, "block", "--size", "-1e-4", "--out", os.path.join(a.work, "x.gdd")],
         "--size must be a positive"),
        ([a.lapping, "block", "--width", "-3e-4", "--out", os.path.join(a.work, "x.gdd")],
         "--width must be a positive"),
        # a 10 cm block of 4.7 um elements: 1.4e12 elements, refused with the memory it needs
        ([a.lapping, "block", "--size", "0.1", "--out", os.path.join(a.work, "x.gdd")],
         "cooking 1.43e+12 elements would need about 12.1 PB of memory"),
        ([a.lapping, "run", "--block", block_path(a), "--concentration", "0.5", "--out",
          os.path.join(a.work, "x")], "do not fit one layer"),
        ([a.lapping, "run", "--block", block_path(a), "--abrasive-radius", "-1e-5", "--out",
          os.path.join(a.work, "x")], "--abrasive-radius must be a positive"),
        ([a.lapping, "run", "--block", block_path(a), "--bogus", "1"], "unknown option '--bogus'"),
    ]
    plain = os.path.join(a.work, "plain.gdd")
    run([a.cooker, "box", "--size", "1e-4", "1e-4", "1e-4", "--count", "300", "--out", plain])
    cases.append(([a.lapping, "run", "--block", plain, "--out", os.path.join(a.work, "x")],
                  "is not a lapping block: it must be periodic along X and Z"))
    for cmd, message in cases:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        check("refused: %s" % message, p.returncode == 1 and message in p.stdout,
              "exit %d: %s" % (p.returncode, p.stdout.strip()[-200:]))


def campaign_arguments(a, out):
    return [a.lapping, "campaign", "--block", block_path(a), "--runs", "reference,speed-plus",
            "--seeds", "2", "--duration-scale", "0.005", "--time-step-ratio", "0.5", "--jobs", "2",
            "--threads", "2", "--out", out]


CAMPAIGN_RUNS = [os.path.join(r, "seed%d" % s) for r in ("reference", "speed-plus") for s in (1, 2)]


def campaign(a):
    out = os.path.join(a.work, "campaign")
    shutil.rmtree(out, ignore_errors=True)  # runs of an older build would be kept
    args = campaign_arguments(a, out)
    run(args)
    stamp = os.path.getmtime(os.path.join(out, "reference", "seed1", "results.json"))
    text = run(args)
    check("a finished run is not redone", "start" not in text and
          os.path.getmtime(os.path.join(out, "reference", "seed1", "results.json")) == stamp)
    t = open(os.path.join(out, "table.md")).read()
    check("the table lists both runs over two seeds", "| reference | référence | 2 |" in t and
          "| speed-plus | vitesse + | 2 |" in t, t)


def restart(a):
    """A run continued from its last checkpoint (checkpoints every 4000 steps, the last one
    before the end) ends as the uninterrupted run: every table and result but the wall time (the top
    wall, the abrasives' drive, the wear detection and the damage log carry their state)."""
    common = ["--block", block_path(a), "--duration", "1e-5", "--time-step-ratio", "0.5",
              "--seed", "2", "--threads", "1", "--quiet"]
    ref, cont = os.path.join(a.work, "restart-reference"), os.path.join(a.work, "restart")
    run([a.lapping, "run"] + common + ["--out", ref])
    run([a.lapping, "run"] + common + ["--out", cont, "--checkpoint-every", "4000"])
    checkpoint = json.loads(run([a.granoo, "info", os.path.join(cont, "checkpoint.gdd"), "--json"]))
    steps = json.load(open(os.path.join(ref, "results.json")))["steps"]
    check("the last checkpoint lies before the end", 0 < checkpoint["iteration"] < steps,
          "%d of %d" % (checkpoint["iteration"], steps))
    run([a.lapping, "run"] + common + ["--out", cont, "--restart"])
    for name in ("Sensors.txt", "BrokenBonds.txt", "Damage.txt", "FinalCracks.txt",
                 "FinalSurface.txt"):
        same = open(os.path.join(ref, name), "rb").read() == open(os.path.join(cont, name), "rb").read()
        check("%s as the uninterrupted run's" % name, same)
    r, c = (comparable_results(d) for d in (ref, cont))
    check("results.json as the uninterrupted run's (but the wall time)", r == c,
          str({k: (r.get(k), c.get(k)) for k in set(r) | set(c) if r.get(k) != c.get(k)}))


def comparable_results(run_dir):
    """A run's results.json without its clocks (those of its last invocation)."""
    results = json.load(open(os.path.join(run_dir, "results.json")))
    for key in ("seconds", "ns_per_element_step"):
        results.pop(key, None)
    for key in ("cpu_time_s", "wall_time_s", "ns_per_element_step"):
        results["run"].pop(key, None)
    return results


def campaign_restart(a):
    out = os.path.join(a.work, "campaign-restart")
    shutil.rmtree(out, ignore_errors=True)
    args = campaign_arguments(a, out) + ["--checkpoint-every", "500"]
    checkpoints = [os.path.join(out, r, "checkpoint.gdd") for r in CAMPAIGN_RUNS]
    print("+", " ".join(args), flush=True)
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    while p.poll() is None and not any(os.path.exists(c) for c in checkpoints):
        time.sleep(0.001)
    p.send_signal(signal.SIGTERM)  # to the campaign only: it passes the signal on
    text = p.communicate()[0]
    print(text)
    check("stopped by SIGTERM: exit status 143", p.returncode == 143, str(p.returncode))
    check("it says how to go on", "the same command continues" in text)
    stopped = [c for c in checkpoints if os.path.exists(c)]
    check("its running runs stopped with a checkpoint", len(stopped) >= 1,
          "%d checkpoints" % len(stopped))
    # A damaged checkpoint fails its run, the file named; restored, the run continues from it.
    damaged = stopped[0]
    kept = open(damaged, "rb").read()
    with open(damaged, "wb") as f:
        f.write(kept[:len(kept) // 2])
    text = run(args, expect=1)
    log = open(os.path.dirname(damaged) + ".log").read()
    check("a damaged checkpoint fails its run, naming the file",
          "cannot restart from '%s'" % damaged in log, log[-300:])
    check("the other stopped runs continue from their checkpoints",
          text.count("from its checkpoint") == len(stopped), "%d stopped" % len(stopped))
    with open(damaged, "wb") as f:
        f.write(kept)
    text = run(args)
    check("the restored checkpoint's run continues from it",
          "continue %s from its checkpoint" % os.path.dirname(damaged) in text)
    check("the finished runs' checkpoints are removed", not any(map(os.path.exists, checkpoints)))
    same_runs(os.path.join(a.work, "campaign"), out, "the uninterrupted campaign")


def same_runs(reference, out, what):
    """Every run of the campaign in `out` as in the campaign `reference` (but the clocks)."""
    for name in CAMPAIGN_RUNS:
        r, c = (comparable_results(os.path.join(d, name)) for d in (reference, out))
        check("%s as in %s" % (name, what), r == c,
              str([k for k in set(r) | set(c) if r.get(k) != c.get(k)]))
        r, c = (open(os.path.join(d, name, "Sensors.txt"), "rb").read() for d in (reference, out))
        check("%s: Sensors.txt as in %s" % (name, what), r == c)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("step", choices=["block", "scene", "bad_arguments", "campaign", "restart",
                                    "campaign_restart"])
    p.add_argument("--lapping", required=True)
    p.add_argument("--granoo", required=True)
    p.add_argument("--cooker", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    globals()[a.step](a)
    if failures:
        sys.exit("FAILED: " + ", ".join(failures))


if __name__ == "__main__":
    main()
