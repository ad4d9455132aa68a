#include "GranOO/DEM/CriticalTimeStep.hpp"

#include "GranOO/DEM/BondUpdate.hpp"
#include "GranOO/DEM/RotationMath.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace DEM {

double CriticalTimeStep::Compute(DiscreteDomain& domain) {
  const DiscreteDomain::Adjacency& adj = domain.GetAdjacency();
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  // Contact stiffness per element: each contact law's tangent dF/d(delta) at the current
  // overlap (a Hertz contact stiffens as it closes: recompute when it matters).
  const ContactArrays& c = domain.Contacts();
  std::vector<double> kContact(e.Size(), 0.);
  for (std::size_t k = 0; k < c.Size(); ++k) {
    kContact[c.first[k]] += c.tangent[k];
    kContact[c.second[k]] += c.tangent[k];
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    double kLinear = kContact[i], kAngular = 0.;
    for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
      const std::uint32_t j = adj.bond[k];
      if (b.broken[j] || b.law[j] == BondLawTable::Plain) continue;
      const BondStiffness stiffness = b.laws.Get(b.law[j]).StableStiffness(b, j);
      kLinear += stiffness.linear;
      kAngular += stiffness.angular;
    }
    if (kLinear > 0.) best = std::min(best, std::sqrt(e.mass[i] / kLinear));
    if (kAngular > 0.) best = std::min(best, std::sqrt(e.inertia[i] / kAngular));
  }
  return best;
}

double CriticalTimeStep::PerInteraction(DiscreteDomain& domain) {
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const ContactArrays& c = domain.Contacts();
  const auto equivalent = [](double a, double b) { return 1. / (1. / a + 1. / b); };
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&best](double m, double k) {
    if (k > 0.) best = std::min(best, std::sqrt(m / k));
  };
  for (std::uint32_t j = 0; j < b.Size(); ++j) {
    if (b.broken[j] || b.law[j] == BondLawTable::Plain) continue;
    const std::uint32_t i1 = b.first[j], i2 = b.second[j];
    const BondStiffness stiffness = b.laws.Get(b.law[j]).StableStiffness(b, j);
    consider(equivalent(e.mass[i1], e.mass[i2]), stiffness.linear);
    consider(equivalent(e.inertia[i1], e.inertia[i2]), stiffness.angular);
  }
  for (std::size_t k = 0; k < c.Size(); ++k)
    consider(equivalent(e.mass[c.first[k]], e.mass[c.second[k]]), c.tangent[k]);
  return best;
}

namespace {

// y holds 6 mass-scaled coordinates per element (3 translations * sqrt(m), 3 rotations *
// sqrt(I)). Returns A y = -M^-1/2 dF/dx M^-1/2 y by a forward difference of the bond forces.
void ApplyStiffness(const DiscreteDomain& reference, DiscreteDomain& work,
                    const std::vector<double>& baseForce, const std::vector<double>& y,
                    double epsilon, std::vector<double>& out) {
  const ElementArrays& r = reference.Elements();
  ElementArrays& e = work.Elements();
  const std::size_t n = r.Size();
  for (std::size_t i = 0; i < n; ++i) {
    const double sm = 1. / std::sqrt(r.mass[i]), si = 1. / std::sqrt(r.inertia[i]);
    e.position.Set(i, r.position.Get(i) + epsilon * sm * Eigen::Vector3d(y[6 * i], y[6 * i + 1], y[6 * i + 2]));
    const Eigen::Vector3d turn = epsilon * si * Eigen::Vector3d(y[6 * i + 3], y[6 * i + 4], y[6 * i + 5]);
    e.orientation.Set(i, (RotationMath::FromRotationVector(turn) * r.orientation.Get(i)).normalized());
  }
  e.force.Fill(0.);
  e.torque.Fill(0.);
  BondUpdate::Apply(work, {false, false});
  for (std::size_t i = 0; i < n; ++i) {
    const double sm = 1. / std::sqrt(r.mass[i]), si = 1. / std::sqrt(r.inertia[i]);
    const Eigen::Vector3d df = e.force.Get(i), dt = e.torque.Get(i);
    for (int c = 0; c < 3; ++c) {
      out[6 * i + c] = -(df[c] - baseForce[6 * i + c]) * sm / epsilon;
      out[6 * i + 3 + c] = -(dt[c] - baseForce[6 * i + 3 + c]) * si / epsilon;
    }
  }
}

double Norm(const std::vector<double>& v) {
  double s = 0.;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

} // namespace

CriticalTimeStep::Stability CriticalTimeStep::EstimateStabilityLimit(const DiscreteDomain& domain,
                                                                     int iterations) {
  const std::size_t n = domain.ElementCount();
  DiscreteDomain work = domain;
  std::vector<double> base(6 * n), y(6 * n), ay(6 * n);
  work.Elements().force.Fill(0.);
  work.Elements().torque.Fill(0.);
  BondUpdate::Apply(work, {false, false});
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      base[6 * i + c] = work.Elements().force.Get(i)[c];
      base[6 * i + 3 + c] = work.Elements().torque.Get(i)[c];
    }
  // Perturbation size: 1e-7 of the smallest radius in displacement (linear regime, far above
  // round-off of the forces).
  const double rMin = *std::min_element(domain.Elements().radius.begin(), domain.Elements().radius.end());
  const double mMin = *std::min_element(domain.Elements().mass.begin(), domain.Elements().mass.end());
  const double epsilon = 1e-7 * rMin * std::sqrt(mMin);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1., 1.);
  for (double& v : y) v = u(rng);
  double lambda = 0.;
  for (int it = 0; it < iterations; ++it) {
    const double norm = Norm(y);
    for (double& v : y) v /= norm;
    ApplyStiffness(domain, work, base, y, epsilon, ay);
    double rayleigh = 0.;
    for (std::size_t k = 0; k < y.size(); ++k) rayleigh += y[k] * ay[k];
    lambda = std::max(lambda, rayleigh);
    y.swap(ay);
  }
  Stability s;
  s.maxFrequency = std::sqrt(lambda);
  s.criticalStep = lambda > 0. ? 2. / s.maxFrequency : std::numeric_limits<double>::infinity();
  return s;
}

} // namespace DEM
