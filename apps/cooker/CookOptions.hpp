#pragma once

#include "CompactionParameters.hpp"
#include "Container.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>

// What `cooker cylinder` and `cooker box` are asked for (SI units).
struct CookOptions {
  enum class Method { Dynamic, Growth };
  // cut: compacted in walls larger by a margin, then cut to the target (default);
  // walls: the target's walls bound the sample (flat faces, ordered outer layer).
  enum class Surface { Cut, Walls };

  Container::Kind shape = Container::Kind::Cylinder;
  double length = 0., radius = 0.;                    // cylinder, axis x
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     // box edges
  std::array<bool, 3> periodic = {false, false, false}; // box: periodic axes (growth, walls)
  long count = 0;
  double dispersion = 0.25;                           // chi, thesis eq 3.6
  std::uint64_t seed = 1;
  double density = 2201.;                             // kg/m^3
  Method method = Method::Dynamic;
  Surface surface = Surface::Cut;
  double contactTolerance = 0.01;                     // bond when gap < this x mean radius
  bool verbose = false;
  CompactionParameters parameters;
};
