#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace DEM {

// Four contiguous component arrays for per-object unit quaternions (w is the real part).
struct QuaternionArray {
  std::vector<double> w, x, y, z;

  std::size_t Size() const { return w.size(); }
  void Resize(std::size_t n) {
    w.resize(n, 1.);
    x.resize(n, 0.);
    y.resize(n, 0.);
    z.resize(n, 0.);
  }
  void PushBack(const Eigen::Quaterniond& q) {
    w.push_back(q.w());
    x.push_back(q.x());
    y.push_back(q.y());
    z.push_back(q.z());
  }
  Eigen::Quaterniond Get(std::size_t i) const { return {w[i], x[i], y[i], z[i]}; }
  void Set(std::size_t i, const Eigen::Quaterniond& q) {
    w[i] = q.w();
    x[i] = q.x();
    y[i] = q.y();
    z[i] = q.z();
  }
  bool operator==(const QuaternionArray& o) const {
    return w == o.w && x == o.x && y == o.y && z == o.z;
  }
};

} // namespace DEM
