#!/usr/bin/env bash
# README command A: set up, build, cook a small cylinder and run the quasi-static tension
# demo on it (examples/tension), printing the macroscopic Young's modulus and Poisson ratio.
# GRANOO_BUILD_DIR=<dir> uses an existing build there instead of setting up and building ./build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -n "${GRANOO_BUILD_DIR:-}" ]]; then
  bin="$(cd "$GRANOO_BUILD_DIR" && pwd)/bin"
else
  "$root/scripts/build.sh"
  bin="$root/build/bin"
fi
work="$root/Results-demo"
mkdir -p "$work"
cd "$work"
start=$SECONDS
echo "== cooking a compacted cylinder (length 20 mm, radius 2.5 mm, 2000 elements, thesis §3.3)"
"$bin/cooker" cylinder --length 0.02 --radius 0.0025 --count 2000 --out cylinder.gdd
# A random packing's slowest mode (bending of the whole cylinder) needs more iterations than
# the default's 14000 to settle: 30000 put E_M within 1e-3 of its converged value.
echo "== running examples/tension/Tension.inp (30000 iterations)"
# One thread: on 2000 elements a second OpenMP thread gains little, and on a busy machine
# threads that wait on each other for a core make the run many times slower.
"$bin/granoo" run "$root/examples/tension/Tension.inp" -D sample="$work/cylinder.gdd" \
  -D out="$work/tension" -D iterations=30000 --threads 1
results="$work/tension/results.json"
value() { sed -n "s/^ *\"$1\": *\([^,]*\),*$/\1/p" "$results"; }
echo "== results in $work/tension (results.json, Sensors.txt), $((SECONDS - start)) s"
awk -v e="$(value young_modulus)" -v nu="$(value poisson_ratio)" 'BEGIN {
  printf "E_M  = %.2f GPa   (macroscopic Young modulus, thesis eq 3.11)\n", e / 1e9
  printf "nu_M = %.4f       (macroscopic Poisson ratio, thesis eq 3.12)\n", nu }'
