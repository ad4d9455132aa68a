#pragma once

#include "CompactionEngine.hpp"

#include <string>

// Every parameter of the compactions (thesis §3.3.1, GAP-18: the thesis gives none), in the
// reduced units of Packing (lengths in mean radii r, masses in masses of a mean sphere m,
// contact stiffness k = 1, times in sqrt(m / k)). apps/cooker/README.md explains the choices.
struct CompactionParameters {
  CompactionEngine::Parameters contact; // k = 1, zeta = 0.3, mu = 0.5 (shear wall), dt factor, skin

  // --- dynamic compaction (pressure wall, shear wall, repulsive lateral walls)
  double gridGap = 0.02;              // nearest grid sites 2 rMax (1 + gridGap) apart
  double initialSpeed = 0.05;         // random initial speed of the elements [r / time]
  double compactionPressure = 2e-2;   // pressure wall load while compacting [k / r]
  double finalPressure = 2e-3;        // load at the end [k / r]
  double wallMassLayers = 1.;         // pressure wall mass, in layers (2 r thick, f = 0.6) of elements
  double shearAmplitude = 1.;         // shear wall displacement amplitude along y [r]
  double shearPeriod = 100.;          // [time]
  int shearCycles = 3;
  double compactionDrag = 0.01;       // background drag gamma while compacting [1 / time]
  // Radius servo that makes the sample fill the target length: d ln s / dt =
  // -(x_wall - x_target) / (L servoTime), at most servoRateMax in magnitude.
  double servoTime = 200.;
  double servoRateMax = 1e-4;

  // --- growth (radius inflation inside the fixed target walls)
  double growthRate = 1e-3;           // d ln s / dt while inflating [1 / time]
  double growthPressure = 3.;         // inflate until the contacts' pressure is this x finalPressure

  // --- stability ("stop when the domain is stable"): the final state is a mechanical
  // equilibrium found by FIRE minimisation: rms net force on the elements below
  // forceTolerance x the mean contact force (and the pressure wall's net force below
  // forceTolerance x its load), with the pressure wall at the target length
  double forceTolerance = 1e-2;
  double positionTolerance = 1e-3;    // |x_wall - x_target| / L (dynamic)
  double pressureTolerance = 0.02;    // |P / finalPressure - 1| (growth)
  double settleDrag = 0.05;           // damped dynamics before the first minimisation ...
  double settleKineticRatio = 0.2;    // ... until kinetic / potential energy is below this
  int fitIterations = 8;              // minimise / rescale rounds at most
  long minimiserSteps = 20000;        // per round at most
  double checkInterval = 50.;         // progress and compression checks [time]
  double compressKineticRatio = 0.1;  // end of the compression: kinetic / potential energy
  double stopCoordination = 0.;       // > 0: stop the compaction (growth method) as soon as the
                                      // contact coordination 2 contacts / N reaches it, without
                                      // the stabilisation (the "badly compacted" samples of
                                      // thesis §3.6.6); 0: compact fully
  double maxTime = 30000.;            // MD phases give up (the sample is flagged unstable)

  // Sets one parameter by its name above (the cooker's hidden --set name=value,... option, for
  // studies); throws Util::Error on an unknown name.
  void Set(const std::string& name, double value);
};
