#!/usr/bin/env bash
# README command A: set up, build, cook a small cylinder and run the quasi-static tension
# demo on it (examples/tension), printing the macroscopic Young's modulus and Poisson ratio,
# then a reduced lapping scene (granoo-lapping), printing its cracks, c90 and roughness.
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

# The product's purpose: the lapping of fused silica (thesis ch.4), on a reduced scene.
echo "== the lapping of fused silica (docs/lapping.md): a reduced scene, a 75 um silica block"
echo "   lapped for 120 us (the thesis's reference run: a 150 um block lapped for 1 ms)"
"$bin/granoo-lapping" block --size 75e-6 --threads 2 --quiet --out "$work/lapping-block.gdd"
"$bin/granoo-lapping" run --block "$work/lapping-block.gdd" --duration 1.2e-4 \
  --time-step-ratio 0.5 --threads 2 --quiet --out "$work/lapping" > "$work/lapping.log"
results="$work/lapping/results.json"
echo "== results in $work/lapping (results.json, the figures), $((SECONDS - start)) s in all"
awk -v n="$(value cracks)" -v c="$(value c90_likelihood)" -v rms="$(value rms)" \
    -v rms0="$(value rms_initial)" -v rmsl="$(value rms_lines)" \
    -v f="$(value peak_force)" -v p="$(value preload_force)" 'BEGIN {
  printf "cracks left under the lapped surface (broken bonds): %d (the thesis, after 1 ms: about a hundred)\n", n
  printf "depth above which 9 cracks in 10 lie (c90): %.1f um (from their mean depth; the thesis: 17 um after 1 ms)\n", c * 1e6
  printf "roughness of the lapped surface (rms): %.2f um as a profilometer ball reads it, polished at the start: %.2f um\n", rms * 1e6, rms0 * 1e6
  printf "  the same surface read by bare vertical lines, as the thesis read it: %.2f um (the thesis: 10.8 um after 1 ms)\n", rmsl * 1e6
  printf "largest force on the block: %.0f times the machine'"'"'s preload (the thesis: about 1000 times)\n", f / p }'
echo "figures: $work/lapping/histogram.png (the cracks' depths), wall_force.png (the force"
echo "         peaks), surface.png (the lapped surface), c90.png, top_wall.png, broken_bonds.png"
