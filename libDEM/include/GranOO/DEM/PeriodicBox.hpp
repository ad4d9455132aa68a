#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <optional>
#include <string>

namespace DEM {

// The periodicity of a domain along any subset of X, Y, Z (docs/model.md, "Periodic domains").
// Along a periodic axis the domain repeats with period `length` from `lower`: every pair of
// elements interacts through its nearest image (bonds and contacts alike). Positions are kept
// unwrapped, continuous in time, so displacements, sensors and boundary conditions see the
// real motion; the wrapped position (inside [lower, lower + length)) and the wrap count of an
// element are derived from it (Wrap) for output and for the neighbour search.
struct PeriodicBox {
  std::array<bool, 3> periodic = {false, false, false};
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d length = Eigen::Vector3d::Zero(); // the periods (periodic axes only)

  bool Any() const { return periodic[0] || periodic[1] || periodic[2]; }
  // The period along each axis, 0 along the others (the kernels' branch-free form).
  double Period(int axis) const { return periodic[axis] ? length[axis] : 0.; }
  double InversePeriod(int axis) const { return periodic[axis] ? 1. / length[axis] : 0.; }
  // Component d of a separation reduced to its nearest image along axis.
  double Reduce(int axis, double d) const {
    return periodic[axis] ? d - length[axis] * std::nearbyint(d / length[axis]) : d;
  }
  // A separation reduced to its nearest image.
  Eigen::Vector3d Nearest(const Eigen::Vector3d& d) const {
    return {Reduce(0, d.x()), Reduce(1, d.y()), Reduce(2, d.z())};
  }
  // The vector from `from` to the nearest image of `to`.
  Eigen::Vector3d Separation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    return Nearest(to - from);
  }
  // How many periods x lies above the base box along axis (0 along a non-periodic axis).
  long WrapCount(int axis, double x) const {
    return periodic[axis] ? static_cast<long>(std::floor((x - lower[axis]) / length[axis])) : 0;
  }
  Eigen::Vector3d Wrapped(const Eigen::Vector3d& x) const {
    Eigen::Vector3d w = x;
    for (int a = 0; a < 3; ++a) w[a] -= static_cast<double>(WrapCount(a, x[a])) * Period(a);
    return w;
  }
  // "xz"-style name of the periodic axes ("" when none).
  std::string Axes() const;
  // Axis letters: "x", "y", "z" for 0, 1, 2; and the axis of a letter (either case), -1 for
  // any other character.
  static std::string AxisName(int axis) { return std::string(1, static_cast<char>('x' + axis)); }
  static int AxisOf(char letter) {
    const int a = (letter | 0x20) - 'x';
    return a >= 0 && a <= 2 ? a : -1;
  }
  // The axes named by such a text (letters x, y, z, each at most once, any case); nullopt when
  // it names anything else.
  static std::optional<std::array<bool, 3>> ParseAxes(const std::string& axes);
  // Empty when the box is usable (every period finite and positive), else what is wrong.
  std::string Defect() const;
  bool operator==(const PeriodicBox& o) const {
    return periodic == o.periodic && lower == o.lower && length == o.length;
  }
};

} // namespace DEM
