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
  if (!(options.skin > 0.) || !std::isfinite(options.skin))
    throw Util::Error("contact detection: the skin must be a positive fraction of the mean "
                      "radius, not " + std::to_string(options.skin));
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

bool ContactUpdate::NeedsRebuild(const ElementArrays& e) const {
  if (built_.Size() != e.Size() || rebuilds_ == 0) return true;
  double largest = 0.;
  for (std::size_t i = 0; i < e.Size(); ++i) {
    const double dx = e.position.x[i] - built_.x[i], dy = e.position.y[i] - built_.y[i],
                 dz = e.position.z[i] - built_.z[i];
    largest = std::max(largest, dx * dx + dy * dy + dz * dz);
  }
  return !(largest <= 0.25 * skin_ * skin_); // moved more than half the skin (or NaN)
}

void ContactUpdate::Rebuild(const ElementArrays& e) {
  const std::size_t n = e.Size();
  std::vector<double> sorted(e.radius);
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double large = 2. * sorted[n / 2];
  double meanRadius = 0., ordinary = 0.;
  std::vector<std::uint32_t> big;
  for (std::uint32_t i = 0; i < n; ++i) {
    meanRadius += e.radius[i] / double(n);
    if (e.radius[i] > large) big.push_back(i);
    else ordinary = std::max(ordinary, e.radius[i]);
  }
  skin_ = options_.skin * meanRadius;
  const auto isBig = [&](std::uint32_t i) { return e.radius[i] > large; };
  const auto keep = [&](std::uint32_t i, std::uint32_t j) {
    const double reach = e.radius[i] + e.radius[j] + skin_;
    if ((e.position.Get(j) - e.position.Get(i)).squaredNorm() < reach * reach)
      candidates_.emplace_back(std::min(i, j), std::max(i, j));
  };
  candidates_.clear();
  const double cell = 2. * ordinary + skin_;
  grid_.Build(e.position.x, e.position.y, e.position.z, cell);
  grid_.ForEachPair(e.position.x, e.position.y, e.position.z, cell,
                    [&](std::uint32_t i, std::uint32_t j) {
                      if (!isBig(i) && !isBig(j)) keep(i, j);
                    });
  for (std::size_t a = 0; a < big.size(); ++a) {
    const std::uint32_t l = big[a];
    grid_.ForEachNear(e.position.x, e.position.y, e.position.z, e.position.Get(l),
                      e.radius[l] + ordinary + skin_, [&](std::uint32_t j) {
                        if (!isBig(j)) keep(l, j);
                      });
    for (std::size_t b = a + 1; b < big.size(); ++b) keep(l, big[b]);
  }
  std::sort(candidates_.begin(), candidates_.end());
  built_ = e.position;
  ++rebuilds_;
}

void ContactUpdate::Apply(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  ContactArrays& c = domain.Contacts();
  c.Clear();
  if (e.Size() < 2) return;
  const std::uint8_t id = c.LawId(name_);
  if (options_.progressiveRupture) ReleaseSeparated(domain);
  const std::vector<double>& release = domain.Bonds().releaseLength;
  if (NeedsRebuild(e)) Rebuild(e);
  const BondArrays& b = domain.Bonds();
  for (const auto& [i, j] : candidates_) {
    const Eigen::Vector3d d = e.position.Get(j) - e.position.Get(i);
    const double distance = d.norm();
    double overlap = e.radius[i] + e.radius[j] - distance;
    if (overlap <= 0.) continue;
    const std::uint32_t bond = BondBetween(domain, i, j);
    if (bond != NoBond && !b.broken[bond]) continue;
    if (bond != NoBond && options_.progressiveRupture && release[bond] > 0.)
      overlap = release[bond] - distance; // the spring of Fig 4.7
    if (overlap <= 0.) continue;
    c.first.push_back(i);
    c.second.push_back(j);
    c.law.push_back(id);
    c.overlap.push_back(overlap);
    c.normal.PushBack(d / distance);
    c.stiffness.push_back(law_->PairConstant(e, i, j));
  }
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
