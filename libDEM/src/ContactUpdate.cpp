#include "GranOO/DEM/ContactUpdate.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace DEM {

namespace {

constexpr std::uint32_t NoBond = UINT32_MAX;

// The bond tying i and j, an intact one first; NoBond when there is none.
std::uint32_t BondBetween(DiscreteDomain& domain, std::uint32_t i, std::uint32_t j) {
  const auto& adj = domain.GetAdjacency();
  const BondArrays& b = domain.Bonds();
  std::uint32_t found = NoBond;
  for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
    const std::uint32_t bond = adj.bond[k];
    if (b.first[bond] != j && b.second[bond] != j) continue;
    if (!b.broken[bond]) return bond;
    found = bond;
  }
  return found;
}

// Ends the progressive-rupture springs of the pairs that no longer overlap.
void ReleaseSeparated(DiscreteDomain& domain) {
  const ElementArrays& e = domain.Elements();
  BondArrays& b = domain.Bonds();
  for (std::size_t k = 0; k < b.Size(); ++k) {
    if (b.releaseLength[k] == 0.) continue;
    const std::uint32_t i = b.first[k], j = b.second[k];
    if ((e.position.Get(j) - e.position.Get(i)).norm() >= e.radius[i] + e.radius[j])
      b.releaseLength[k] = 0.;
  }
}

} // namespace

std::uint8_t ContactArrays::LawId(const std::string& name) {
  const auto it = std::find(lawNames.begin(), lawNames.end(), name);
  if (it != lawNames.end()) return static_cast<std::uint8_t>(it - lawNames.begin());
  if (lawNames.size() >= 255) throw Util::Error("too many contact laws in one domain");
  lawNames.push_back(name);
  return static_cast<std::uint8_t>(lawNames.size() - 1);
}

ContactUpdate::ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                             const Options& options)
    : name_(ContactLawFactory::Instance().Get(law).name),
      law_(ContactLawFactory::Instance().Create(law)), options_(options) {
  if (!(options.dampingRatio >= 0. && options.dampingRatio < 1.))
    throw Util::Error("contact law " + name_ + ": the damping ratio must lie in [0, 1), not " +
                      std::to_string(options.dampingRatio));
  if (parameters.size() != ContactLawFactory::Instance().Get(law).attributes.size())
    throw Util::Error("contact law " + name_ + ": " + std::to_string(parameters.size()) +
                      " parameters given, " +
                      std::to_string(ContactLawFactory::Instance().Get(law).attributes.size()) +
                      " expected");
  try {
    law_->CheckParameters(parameters);
  } catch (const ContactLaw::ParameterError& e) {
    throw Util::Error("contact law " + name_ + ": " + e.attribute + ": " + e.what(), {}, e.hint);
  }
  law_->Configure(parameters);
}

void ContactUpdate::Apply(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  ContactArrays& c = domain.Contacts();
  c.Clear();
  if (e.Size() < 2) return;
  const std::uint8_t id = c.LawId(name_);
  if (options_.progressiveRupture) ReleaseSeparated(domain);
  const std::vector<double>& release = domain.Bonds().releaseLength;
  const double rMax = *std::max_element(e.radius.begin(), e.radius.end());
  grid_.Build(e.position.x, e.position.y, e.position.z, 2. * rMax);
  grid_.ForEachPair(e.position.x, e.position.y, e.position.z, 2. * rMax,
                    [&](std::uint32_t i, std::uint32_t j) {
                      const Eigen::Vector3d d = e.position.Get(j) - e.position.Get(i);
                      const double distance = d.norm();
                      double overlap = e.radius[i] + e.radius[j] - distance;
                      if (overlap <= 0.) return;
                      const std::uint32_t bond = BondBetween(domain, i, j);
                      if (bond != NoBond && !domain.Bonds().broken[bond]) return;
                      if (bond != NoBond && options_.progressiveRupture && release[bond] > 0.)
                        overlap = release[bond] - distance; // the spring of Fig 4.7
                      if (overlap <= 0.) return;
                      c.first.push_back(i);
                      c.second.push_back(j);
                      c.law.push_back(id);
                      c.overlap.push_back(overlap);
                      c.normal.PushBack(d / distance);
                      c.stiffness.push_back(law_->PairConstant(e, i, j));
                    });
  for (auto* column : {&c.damping, &c.normalForce, &c.tangent}) column->assign(c.Size(), 0.);
  law_->Compute({e, c, id, options_.dampingRatio, 0.5 * domain.timeStep, options_.limitForce},
                0, static_cast<long>(c.Size()));
  for (std::size_t k = 0; k < c.Size(); ++k) {
    const Eigen::Vector3d f = c.normalForce[k] * c.normal.Get(k);
    e.force.Add(c.first[k], -f);
    e.force.Add(c.second[k], f);
  }
}

} // namespace DEM
