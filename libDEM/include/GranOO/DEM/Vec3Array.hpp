#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace DEM {

// Three contiguous component arrays (structure of arrays) for a per-object 3D vector quantity.
struct Vec3Array {
  std::vector<double> x, y, z;

  std::size_t Size() const { return x.size(); }
  void Resize(std::size_t n, double value = 0.) {
    x.resize(n, value);
    y.resize(n, value);
    z.resize(n, value);
  }
  void Fill(double value) {
    std::fill(x.begin(), x.end(), value);
    std::fill(y.begin(), y.end(), value);
    std::fill(z.begin(), z.end(), value);
  }
  void PushBack(const Eigen::Vector3d& v) {
    x.push_back(v.x());
    y.push_back(v.y());
    z.push_back(v.z());
  }
  Eigen::Vector3d Get(std::size_t i) const { return {x[i], y[i], z[i]}; }
  void Set(std::size_t i, const Eigen::Vector3d& v) {
    x[i] = v.x();
    y[i] = v.y();
    z[i] = v.z();
  }
  void Add(std::size_t i, const Eigen::Vector3d& v) {
    x[i] += v.x();
    y[i] += v.y();
    z[i] += v.z();
  }
  std::vector<double>& Component(int c) { return c == 0 ? x : c == 1 ? y : z; }
  const std::vector<double>& Component(int c) const { return c == 0 ? x : c == 1 ? y : z; }
  bool operator==(const Vec3Array& o) const { return x == o.x && y == o.y && z == o.z; }
};

} // namespace DEM
