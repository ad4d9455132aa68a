#!/bin/sh
# The figures of a Tension.inp run, as the thesis shows them (Figs 3.11-3.13): the support's
# reaction (the load) and the displacement of the pulled face against time, and the energy
# partition (kinetic, strain in tension / bending / torsion, work of the load) against time.
#   examples/tension/plot.sh [OUT]        OUT: the run's output folder (default Results-tension)
# Writes OUT/load.png, OUT/displacement.png and OUT/energy.png with granoo-plot (the one next to
# this script's build, else on PATH; GRANOO_PLOT overrides it).
set -eu
out=${1:-Results-tension}
plot=${GRANOO_PLOT:-granoo-plot}
sensors=$out/Sensors.txt
"$plot" "$sensors" --x Time --y Support_ForceX --title "Tension: reaction of the clamped face" \
  --out "$out/load.png"
"$plot" "$sensors" --x Time --y xMax_DisplacementX --scale-y 1e6 \
  --title "Tension: mean displacement of xMax [um]" --out "$out/displacement.png"
"$plot" "$sensors" --x Time --y Energy_Kinetic Energy_Tension Energy_Bending Energy_Torsion \
  Energy_ExternalWork --title "Tension: energy partition" --out "$out/energy.png"
