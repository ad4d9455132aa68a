#!/usr/bin/python3
"""The campaigns shared among MPI ranks (tests/cluster/CMakeLists.txt): each step runs under
`mpirun -np 2` what another test ran on one process and requires the same results.

  run_mpi_test.py STEP --mpirun M --work W [--ranks test_Ranks]
                       [--calibrate K --calibration-work C]
                       [--lapping L --lapping-work P]

calibrate: granoo-calibrate --quick on calibrate.roundtrip's sample and targets, one thread on
  each of two ranks: calibration.json equal to roundtrip's (two threads, one process) in every
  key but the wall time, threads and ranks, and runs.csv in every column but the seconds.
ranks: test_Ranks on two ranks (GRANOO_EXPECT_RANKS=2): the exchange of texts between them.
campaign: lapping.campaign's four runs on two ranks, one run at a time on each: every
  results.json (but the clocks) and Sensors.txt equal to those of the local campaign (two runs
  at a time, one thread each), and rank 0's table lists them all.
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

# The runner, the checks and the comparison of two campaigns of the lapping tests.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lapping"))
from run_lapping_test import check, failures, run, same_runs  # noqa: E402


def mpirun(a, n):
    """The launch of n ranks: Open MPI refuses root without its two variables, and a machine
    with fewer cores than ranks without --oversubscribe."""
    version = subprocess.run([a.mpirun, "--version"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True).stdout
    if "open-mpi.org" not in version and "Open MPI" not in version:
        return [a.mpirun, "-n", str(n)]
    if os.geteuid() == 0:
        os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return [a.mpirun, "-np", str(n), "--oversubscribe"]


def without(d, keys):
    return {k: v for k, v in d.items() if k not in keys}


def ranks(a):
    os.environ["GRANOO_EXPECT_RANKS"] = "2"
    run(mpirun(a, 2) + [a.ranks])


def calibrate(a):
    local = os.path.join(a.calibration_work, "calibration")
    reference = json.load(open(os.path.join(local, "calibration.json")))
    t = reference["targets"]
    out = os.path.join(a.work, "calibration-mpi")
    shutil.rmtree(out, ignore_errors=True)
    text = run(mpirun(a, 2) + [a.calibrate, "--sample", reference["sample"], "--young",
                               repr(t["young_modulus"]), "--poisson", repr(t["poisson_ratio"]),
                               "--density", repr(t["density"]), "--strength",
                               repr(t["failure_stress"]), "--quick", "--threads", "1",
                               "--out", out])
    check("one report, from rank 0", text.count("-> %s/calibration.json" % out) == 1, text)
    shared = json.load(open(os.path.join(out, "calibration.json")))
    check("two ranks reported", shared["ranks"] == 2, str(shared["ranks"]))
    clocks = ("wall_time_s", "threads", "ranks")
    r, s = without(reference, clocks), without(shared, clocks)
    check("calibration.json as the local calibration's", r == s,
          str({k: (r.get(k), s.get(k)) for k in set(r) | set(s) if r.get(k) != s.get(k)}))

    def runs(d):
        rows = list(csv.DictReader(open(os.path.join(d, "runs.csv"))))
        return [without(row, ("seconds",)) for row in rows]
    check("runs.csv as the local calibration's (but the seconds)", runs(local) == runs(out))


def campaign(a):
    local = os.path.join(a.lapping_work, "campaign")
    out = os.path.join(a.work, "campaign-mpi")
    shutil.rmtree(out, ignore_errors=True)
    text = run(mpirun(a, 2) + [a.lapping, "campaign", "--block",
                               os.path.join(a.lapping_work, "block.gdd"), "--runs",
                               "reference,speed-plus", "--seeds", "2", "--duration-scale",
                               "0.005", "--time-step-ratio", "0.5", "--jobs", "1", "--threads",
                               "1", "--out", out])
    for rank in (0, 1):
        check("rank %d ran two of the runs" % rank,
              text.count("campaign (rank %d): done" % rank) == 2, text)
    same_runs(local, out, "the local campaign")
    t = open(os.path.join(out, "table.md")).read()
    check("rank 0's table lists both runs over two seeds", "| reference | référence | 2 |" in t and
          "| speed-plus | vitesse + | 2 |" in t, t)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("step", choices=["ranks", "calibrate", "campaign"])
    p.add_argument("--mpirun", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--ranks")
    p.add_argument("--calibrate")
    p.add_argument("--calibration-work")
    p.add_argument("--lapping")
    p.add_argument("--lapping-work")
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    globals()[a.step](a)
    if failures:
        sys.exit("FAILED: " + ", ".join(failures))


if __name__ == "__main__":
    main()
