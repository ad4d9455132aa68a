#include "GranOO/DEM/FabricAnisotropy.hpp"

#include <cmath>
#include <limits>

namespace DEM {

FabricAnisotropy::FabricAnisotropy(const GeodesicSphere& sphere)
    : sphere_(&sphere), counts_(sphere.FacetCount(), 0) {}

void FabricAnisotropy::Clear() {
  std::fill(counts_.begin(), counts_.end(), 0);
  contacts_ = 0;
}

void FabricAnisotropy::Add(const Eigen::Vector3d& direction) {
  ++counts_[sphere_->FacetOf(direction)];
  ++counts_[sphere_->FacetOf(-direction)];
  ++contacts_;
}

double FabricAnisotropy::Value() const {
  if (contacts_ == 0) return 0.;
  const std::size_t n = counts_.size();
  const double total = 2. * static_cast<double>(contacts_);
  double sum = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(counts_[i]) / total;
    const double p = sphere_->SolidAngle(i) / (4. * M_PI);
    sum += (f - p) * (f - p);
  }
  return sum / static_cast<double>(n); // thesis eq 3.7 (expected frequency p_i, see header)
}

double FabricAnisotropy::Noise() const { return NoiseFor(contacts_, *sphere_); }

double FabricAnisotropy::NoiseFor(std::size_t contacts, const GeodesicSphere& sphere) {
  if (contacts == 0) return std::numeric_limits<double>::infinity();
  const std::size_t n = sphere.FacetCount();
  double p2 = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = sphere.SolidAngle(i) / (4. * M_PI);
    p2 += p * p;
  }
  return (1. - 2. * p2) / (2. * static_cast<double>(n) * static_cast<double>(contacts));
}

} // namespace DEM
