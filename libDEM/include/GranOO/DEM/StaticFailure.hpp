#pragma once

#include "GranOO/DEM/StaticSolver.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace DEM {

// Displacement-controlled loading to fracture by successive static solutions (the quasi-static
// rupture tests of thesis §3.6.2-3.6.4 without dynamics, docs/decisions.md "Static solver").
//
// The imposed placements are a one-parameter family prescribe(lambda). At each increment the
// static equilibrium is solved; every beam whose maximum principal stress reaches its
// threshold (stress ratio >= 1, thesis eqs 3.21-3.23 as BondUpdate computes it) is broken and the
// equilibrium re-solved at the same lambda, until none breaks. The response being linear
// before damage, the next lambda is the one that brings the most stressed intact beam just past
// its threshold (lambda / maxRatio, times 1 + overshoot), capped by maxIncrement, so the first
// breaks, and the peak, are hit to within `overshoot`; the displacements of the last
// equilibrium, scaled to the new lambda, are the starting guess. The run stops once the measured load
// (measure(), e.g. the reaction on a face) has dropped below (1 - drop) times its peak, or when a
// cascade of breaks leaves no equilibrium (an unstable crack). No equilibrium at a new lambda,
// before any break of the cascade, is an error.
class StaticFailure {
public:
  struct Options {
    double initialFactor = 1e-3; // first lambda
    double maxIncrement = 0.05;  // largest lambda step
    double overshoot = 1e-3;    // relative step past the predicted next break
    double drop = 0.5;          // stop when |measure| < (1 - drop) peak after the peak
    double maxFactor = 1e3;     // stop (not failed) beyond this lambda
    int maxSteps = 5000;        // increments + re-solves, a safeguard
    // Looser than an elastic test's: the stress ratios are needed to ~1e-4, and each solve
    // then costs about one Newton iteration.
    StaticSolver::Options solver = LooseSolver();
  };
  static StaticSolver::Options LooseSolver() {
    StaticSolver::Options o;
    o.tolerance = 1e-5;
    return o;
  }
  struct Point {
    double factor = 0.;      // lambda
    double measure = 0.;     // measure() at equilibrium
    std::size_t broken = 0;  // broken bonds in the domain at that point
  };
  struct Result {
    std::vector<Point> curve; // before and after the breaks of each increment
    std::size_t peak = 0;     // index of the largest |measure| in curve
    // The bonds broken, in the order of the solutions that broke them (ascending index
    // within one): where the crack started, and how it ran.
    std::vector<std::uint32_t> order;
    bool failed = false;      // the load dropped by `drop` after the peak, or unstable
    bool unstable = false;    // a cascade of breaks found no equilibrium
  };

  static Result Run(StaticSolver& solver, DiscreteDomain& domain,
                    const std::function<void(double)>& prescribe,
                    const std::function<double()>& measure, const Options& options);
};

} // namespace DEM
