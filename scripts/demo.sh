#!/usr/bin/env bash
# README command A: set up, build, cook a small cylinder and run the quasi-static tension
# demo on it (examples/tension), printing the macroscopic Young's modulus and Poisson ratio.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
bin="$root/build/bin"
work="$root/Results-demo"
mkdir -p "$work"
cd "$work"
echo "== cooking a lattice cylinder (length 20 mm, radius 2.5 mm, ~2000 elements)"
"$bin/cooker" lattice cylinder --length 0.02 --radius 0.0025 --count 2000 --out cylinder.gdd
echo "== running examples/tension/Tension.inp"
"$bin/granoo" run "$root/examples/tension/Tension.inp" -D sample="$work/cylinder.gdd" \
  -D out="$work/tension"
echo "== results in $work/tension (results.json, Sensors.txt)"
