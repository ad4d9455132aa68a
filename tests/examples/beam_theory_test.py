"""Checks of examples/common/beam_theory.py, the references of the quasi-static and dynamic
validations, against closed forms derived independently of its finite elements:
  - pinned-pinned Timoshenko frequencies, modes 1-3, of a thick beam (L = 8 R): the roots of
    the two-field dispersion relation (timoshenko_pinned_frequency), within 2e-4;
  - a slender clamped-free beam (L = 800 R): the Euler-Bernoulli period, within 1e-4;
  - the static tip deflection of the finite-element cantilever under a tip force against
    F L^3 / (3 E I) + F L / (kappa G S), within 1e-4, at L = 8 R (shear: 3% of it);
  - at L = 8 R the Timoshenko period longer than Euler-Bernoulli's, by 1-6%: a bracket (the
    shear alone softens the static cantilever by 3%; the period goes as the square root of
    the compliance, and the rotary inertia adds to it).
Run by CTest (examples.beam_theory) with /usr/bin/python3; exits 1 on a failed check."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "examples", "common"))
import beam_theory as bt  # noqa: E402

import numpy as np  # noqa: E402

E, NU, RHO, R = 72.5e9, 0.17, 2201., 0.0025
failures = []


def check(name, value, low, high):
    ok = low <= value <= high
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:.6g} (expected in [{low:g}, {high:g}])")
    if not ok:
        failures.append(name)


L = 8. * R
modes = bt.timoshenko_modes(L, E, NU, RHO, R, "pinned-pinned")
for m in (1, 2, 3):
    exact = bt.timoshenko_pinned_frequency(m, L, E, NU, RHO, R)
    check(f"pinned-pinned mode {m}, FE / closed form - 1", modes[m - 1] / exact - 1., -2e-4, 2e-4)

slender = 800. * R
check("slender cantilever, Timoshenko / Euler-Bernoulli period - 1",
      bt.period_bending_timoshenko(slender, E, NU, RHO, R)
      / bt.period_bending_euler(slender, E, RHO, R) - 1., -1e-4, 1e-4)

K, _ = bt.timoshenko_matrices(L, E, NU, RHO, R)
load = np.zeros(K.shape[0])
load[-2] = 1.  # unit force on the tip deflection
tip = np.linalg.solve(K, load)[-2]
check("cantilever tip deflection, FE / closed form - 1",
      tip / bt.tip_deflection_timoshenko(1., L, E, NU, R) - 1., -1e-4, 1e-4)

check("L = 8 R: Timoshenko / Euler-Bernoulli period - 1",
      bt.period_bending_timoshenko(L, E, NU, RHO, R) / bt.period_bending_euler(L, E, RHO, R) - 1.,
      0.01, 0.06)
sys.exit(1 if failures else 0)
