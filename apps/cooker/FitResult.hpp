#pragma once

// What the last phase of a compaction (TargetFit, PressureFit) reports.
struct FitResult {
  bool converged = false; // the last minimisation met the force tolerance, and the fit its target
  int rounds = 0;         // minimise-and-correct rounds done
  double scale = 1.;      // final common radius scale
};
