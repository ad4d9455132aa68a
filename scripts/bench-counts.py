#!/usr/bin/python3
"""Instruction and cache-miss counts per element-step of granoo-bench: a metric that a busy
machine does not disturb, beside the wall-clock ns per element-step.

    /usr/bin/python3 scripts/bench-counts.py [--scene bonded|granular]
        [--elements N | --sample FILE.gdd] [--steps S1,S2] [--tool auto|perf|cachegrind]

Runs `granoo-bench --threads 1` at two step counts and divides the difference of the counts
by elements x (S2 - S1), so that building the sample is not counted. With hardware counters
(`perf stat -e instructions` works) it counts the Release build (build/, -march=native):
instructions, cycles, cache references and misses. Without them it counts with valgrind's
cachegrind (instructions, first-level and last-level data-cache misses of its simulated
caches), which cannot run AVX-512 code: it builds granoo-bench alone in build-counts/ for
x86-64-v3 (AVX2, FMA), so the counts are those of that build, not of the native one. The
report names the commit, the build and the machine.
"""
import argparse
import os
import platform
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def output(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          **kw).stdout


def perf_works():
    try:
        text = output(["perf", "stat", "-x,", "-e", "instructions", "true"])
    except FileNotFoundError:
        return False
    return "<not supported>" not in text and "instructions" in text


def cachegrind_build():
    build = os.path.join(ROOT, "build-counts")
    flags = "-march=x86-64-v3"
    subprocess.run(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DGRANOO_NATIVE=OFF", "-DGRANOO_BUILD_TESTS=OFF",
                    "-DGRANOO_BUILD_BENCHMARKS=OFF", "-DCMAKE_CXX_FLAGS=" + flags],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "--target", "granoo-bench"], check=True)
    return os.path.join(build, "bin", "granoo-bench"), "build-counts (Release, " + flags + ")"


def bench_command(binary, a, steps):
    size = ["--sample", os.path.abspath(a.sample)] if a.sample else ["--elements", str(a.elements)]
    return [binary, "--scene", a.scene] + size + ["--steps", str(steps), "--threads", "1"]


def elements_of(text):
    """Elements stepped per step: the bonded sample's, or both granular boxes' spheres."""
    matches = re.findall(r"sample: (\d+) elements|(\d+) spheres, 6 walls", text)
    counts = [int(n) for pair in matches for n in pair if n]
    if not counts:
        sys.exit("cannot find the element count in granoo-bench's output:\n" + text)
    return sum(counts)


def count_perf(binary, a, steps):
    events = "instructions,cycles,cache-references,cache-misses"
    with tempfile.NamedTemporaryFile("r", suffix=".csv") as f:
        text = output(["perf", "stat", "-x,", "-o", f.name, "-e", events] +
                      bench_command(binary, a, steps))
        counts = {}
        for line in f.read().splitlines():
            fields = line.split(",")
            if len(fields) > 2 and fields[0].strip().isdigit():
                counts[fields[2]] = int(fields[0])
    return elements_of(text), counts


def count_cachegrind(binary, a, steps):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cachegrind.out")
        text = output(["valgrind", "--tool=cachegrind", "--cache-sim=yes",
                       "--cachegrind-out-file=" + out] + bench_command(binary, a, steps))
        events = summary = None
        for line in open(out):
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("summary:"):
                summary = [int(v) for v in line.split()[1:]]
    if not events or not summary:
        sys.exit("cachegrind wrote no summary:\n" + text[-2000:])
    c = dict(zip(events, summary))
    counts = {"instructions": c["Ir"], "D1 misses": c["D1mr"] + c["D1mw"],
              "LL misses": c["DLmr"] + c["DLmw"]}
    return elements_of(text), counts


def machine():
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return "%s, %d cores, %s" % (model, os.cpu_count() or 0, platform.platform())


def commit():
    head = output(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]).strip()
    dirty = output(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"]).strip()
    return head + (" with uncommitted changes" if dirty else "")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scene", default="bonded", choices=["bonded", "granular"])
    p.add_argument("--elements", type=int, default=10000)
    p.add_argument("--sample", help="a cooked sample for the bonded scene (granoo-bench --sample)")
    p.add_argument("--steps", default="100,300", help="two step counts, S1 < S2")
    p.add_argument("--tool", default="auto", choices=["auto", "perf", "cachegrind"])
    a = p.parse_args()
    s1, s2 = (int(s) for s in a.steps.split(","))
    if not 0 < s1 < s2:
        sys.exit("--steps: two step counts S1 < S2")
    tool = a.tool if a.tool != "auto" else ("perf" if perf_works() else "cachegrind")
    if tool == "perf":
        binary, build = os.path.join(ROOT, "build", "bin", "granoo-bench"), "build (Release, native)"
        count = count_perf
    else:
        binary, build = cachegrind_build()
        count = count_cachegrind
    (n1, c1), (n2, c2) = count(binary, a, s1), count(binary, a, s2)
    if n1 != n2:
        sys.exit("the two runs built different samples (%d, %d elements)" % (n1, n2))
    print("commit %s; %s; %s" % (commit(), build, machine()))
    print("%s scene%s, %d elements stepped, 1 thread, counted by %s over steps %d..%d:" %
          (a.scene, " on " + a.sample if a.sample else "", n1, tool, s1, s2))
    for name in c1:
        per_step = (c2[name] - c1[name]) / (n1 * (s2 - s1))
        print("  %-18s %10.1f per element-step" % (name, per_step))


if __name__ == "__main__":
    main()
