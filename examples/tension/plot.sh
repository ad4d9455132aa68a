#!/bin/sh
# The figures of a Tension.inp run, as the thesis shows them (Figs 3.11-3.13): the support's
# reaction (the load) and the displacement of the pulled face against time, and the energy
# partition (kinetic, strain in tension / bending / torsion, work of the load) against time.
#   examples/tension/plot.sh [OUT]        OUT: the run's output folder (default Results-tension)
# Writes OUT/load.png, OUT/displacement.png, OUT/energy.png, OUT/young.png and OUT/poisson.png
# (E_M and nu_M so far, Fig 3.12) with granoo-plot (the one next to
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
# From the end of the load ramp (iteration 1000 of the default): before it E_M is a ratio of
# two small, lagging quantities.
"$plot" "$sensors" --x Iteration --from 1000 --y Tension_YoungModulus --scale-y 1e-9 \
  --title "Tension: E_M so far [GPa] (eqs 3.11, thesis Fig 3.12)" --out "$out/young.png"
"$plot" "$sensors" --x Iteration --from 1000 --y Tension_PoissonRatio \
  --title "Tension: nu_M so far (eq 3.12, thesis Fig 3.12)" --out "$out/poisson.png"
