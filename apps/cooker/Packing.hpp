#pragma once

#include <cstddef>
#include <vector>

// The spheres of a compaction, as structure of arrays, in the compaction's reduced units:
// lengths in target mean radii, masses in masses of a sphere of mean radius (m = r0^3), contact
// stiffness 1, hence times in sqrt(mass / stiffness). Radii are baseRadius * the engine's
// radius scale; masses stay those of the base radii (the compaction's dynamics is fictitious,
// only its final geometry is kept).
struct Packing {
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;
  std::vector<double> fx, fy, fz;
  std::vector<double> baseRadius, radius, mass, inverseMass;

  std::size_t Size() const { return x.size(); }
  void Resize(std::size_t n) {
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz, &baseRadius, &radius, &mass,
                    &inverseMass})
      v->assign(n, 0.);
  }
};
