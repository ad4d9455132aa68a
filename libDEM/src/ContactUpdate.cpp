#include "GranOO/DEM/ContactUpdate.hpp"

#include "GranOO/DEM/ContactLaw.hpp"

#include <algorithm>
#include <cmath>

namespace DEM {

namespace {

bool Bonded(DiscreteDomain& domain, std::uint32_t i, std::uint32_t j) {
  const auto& adj = domain.GetAdjacency();
  const BondArrays& b = domain.Bonds();
  for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
    const std::uint32_t bond = adj.bond[k];
    if (!b.broken[bond] && (b.first[bond] == j || b.second[bond] == j)) return true;
  }
  return false;
}

} // namespace

void ContactUpdate::Apply(DiscreteDomain& domain, const Law& law) {
  ElementArrays& e = domain.Elements();
  ContactArrays& c = domain.Contacts();
  c.Clear();
  if (e.Size() < 2) return;
  const double rMax = *std::max_element(e.radius.begin(), e.radius.end());
  grid_.Build(e.position.x, e.position.y, e.position.z, 2. * rMax);
  grid_.ForEachPair(e.position.x, e.position.y, e.position.z, 2. * rMax,
                    [&](std::uint32_t i, std::uint32_t j) {
                      const Eigen::Vector3d d = e.position.Get(j) - e.position.Get(i);
                      const double distance = d.norm();
                      const double overlap = e.radius[i] + e.radius[j] - distance;
                      if (overlap <= 0. || Bonded(domain, i, j)) return;
                      c.first.push_back(i);
                      c.second.push_back(j);
                      c.kind.push_back(law.kind);
                      c.overlap.push_back(overlap);
                      c.normal.PushBack(d / distance);
                      c.damping.push_back(law.damping);
                      const double k =
                          law.kind == ContactKind::LinearSpring
                              ? law.stiffness
                              : ContactLaw::HertzConstant( // SPEC eqs 4.5-4.7, GAP-1
                                    ContactLaw::EffectiveModulus(law.youngModulus, law.poissonRatio,
                                                                 law.youngModulus, law.poissonRatio),
                                    ContactLaw::EffectiveRadius(e.radius[i], e.radius[j]));
                      c.stiffness.push_back(k);
                      c.normalForce.push_back(0.);
                    });
  for (std::size_t k = 0; k < c.Size(); ++k) {
    const std::uint32_t i = c.first[k], j = c.second[k];
    const Eigen::Vector3d n = c.normal.Get(k);
    const double elastic = c.kind[k] == ContactKind::LinearSpring
                               ? ContactLaw::LinearForce(c.stiffness[k], c.overlap[k])
                               : ContactLaw::HertzForce(c.stiffness[k], c.overlap[k]);
    const double closing = (e.velocity.Get(i) - e.velocity.Get(j)).dot(n); // d(overlap)/dt
    const double force = std::max(0., elastic + c.damping[k] * closing);    // never attractive
    c.normalForce[k] = force;
    e.force.Add(i, -force * n);
    e.force.Add(j, force * n);
  }
}

} // namespace DEM
