#include "GranOO/DEM/ContactUpdate.hpp"

#include "GranOO/DEM/CoulombFriction.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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

ContactUpdate::ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                             const Options& options)
    : ContactUpdate(std::vector<ContactPairLaw>{{"Global", "Global", law, parameters, {}}},
                    options) {}

ContactUpdate::ContactUpdate(std::vector<ContactPairLaw> table, const Options& options)
    : options_(options) {
  const auto checkDamping = [](const std::string& law, double alpha) {
    if (!(alpha >= 0. && alpha < 1.))
      throw Util::Error("contact law " + law + ": the damping ratio must lie in [0, 1), not " +
                        std::to_string(alpha));
  };
  checkDamping("defaults", options.dampingRatio);
  const auto checkFriction = [](double mu) {
    if (!(mu >= 0.) || !std::isfinite(mu))
      throw Util::Error("contact friction: the Coulomb coefficient must be 0 or positive, not " +
                        std::to_string(mu));
  };
  checkFriction(options.friction);
  if (!(options.tangentialStiffness > 0. && options.tangentialStiffness <= 1.))
    throw Util::Error("contact friction: the tangential stiffness ratio must lie in (0, 1], not " +
                          std::to_string(options.tangentialStiffness),
                      {}, "2/7 keeps the tangential modes no faster than the normal ones");
  if (!(options.skin > 0.) || !std::isfinite(options.skin))
    throw Util::Error("contact detection: the skin must be a positive fraction of the mean "
                      "radius, not " + std::to_string(options.skin));
  if (table.empty() || table.size() > 255)
    throw Util::Error("contact detection: the pair-law table needs 1 to 255 rows, not " +
                      std::to_string(table.size()));
  for (ContactPairLaw& entry : table) {
    Row row;
    row.first = SetBit(entry.first);
    row.second = SetBit(entry.second);
    row.firstSet = entry.first;
    row.secondSet = entry.second;
    row.dampingRatio = entry.dampingRatio.value_or(options.dampingRatio);
    friction_.push_back(entry.friction.value_or(options.friction));
    damping_.push_back(row.dampingRatio);
    checkFriction(friction_.back());
    frictional_ = frictional_ || friction_.back() > 0.;
    row.law = entry.law;
    if (entry.law != "None") {
      const ContactLawFactory::Entry& registered = ContactLawFactory::Instance().Get(entry.law);
      row.law = registered.name;
      checkDamping(row.law, row.dampingRatio);
      if (entry.parameters.size() != registered.attributes.size())
        throw Util::Error("contact law " + row.law + ": " +
                          std::to_string(entry.parameters.size()) + " parameters given, " +
                          std::to_string(registered.attributes.size()) + " expected");
      row.contactLaw = registered.creator();
      try {
        row.contactLaw->CheckParameters(entry.parameters);
      } catch (const ContactLaw::ParameterError& e) {
        throw Util::Error("contact law " + row.law + ": " + e.attribute + ": " + e.what(), {},
                          e.hint);
      }
      row.contactLaw->Configure(entry.parameters);
    }
    rows_.push_back(std::move(row));
  }
}

std::uint64_t ContactUpdate::SetBit(const std::string& set) {
  if (set == DiscreteDomain::GlobalSetId) return 0;
  const auto it = std::find(sets_.begin(), sets_.end(), set);
  if (it != sets_.end()) return std::uint64_t(1) << (it - sets_.begin());
  if (sets_.size() == 64) throw Util::Error("a pair-law table may name at most 64 sets");
  sets_.push_back(set);
  return std::uint64_t(1) << (sets_.size() - 1);
}

void ContactUpdate::Check(const DiscreteDomain& domain) const {
  std::string known = DiscreteDomain::GlobalSetId;
  for (const auto& [id, elements] : domain.ElementSets()) known += ", " + id;
  for (const std::string& set : sets_)
    if (!domain.HasElementSet(set))
      throw Util::Error("the contact pair-law table names the element set '" + set +
                            "', which the domain lacks",
                        {}, "known sets: " + known);
  const ElementArrays& e = domain.Elements();
  for (const Row& row : rows_) {
    if (!row.contactLaw || !row.contactLaw->UsesMaterials()) continue;
    for (const std::string& set : {row.firstSet, row.secondSet}) {
      const ElementSet elements = domain.GetElementSet(set);
      for (const std::uint32_t i : elements)
        if (e.material[i] == 0)
          throw Util::Error("contact law " + row.law + " (pairs " + row.firstSet + "/" +
                                row.secondSet + ") reads the moduli of the elements' "
                                "materials, but element " + std::to_string(i) + " of set '" +
                                set + "' has no material",
                            {}, "give the set a material with the plugin SetMaterial, or "
                                "give the law its YoungModulus");
    }
  }
}

void ContactUpdate::MarkSets(DiscreteDomain& domain) {
  if (sets_.empty()) return;
  membership_.assign(domain.ElementCount(), 0);
  for (std::size_t k = 0; k < sets_.size(); ++k)
    for (const std::uint32_t i : domain.ElementSetRef(sets_[k]))
      membership_[i] |= std::uint64_t(1) << k;
}

int ContactUpdate::RowOf(std::uint32_t i, std::uint32_t j) const {
  const std::uint64_t a = sets_.empty() ? 0 : membership_[i];
  const std::uint64_t b = sets_.empty() ? 0 : membership_[j];
  const auto in = [](std::uint64_t member, std::uint64_t set) { return !set || (member & set); };
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    if ((in(a, row.first) && in(b, row.second)) || (in(b, row.first) && in(a, row.second)))
      return row.contactLaw ? static_cast<int>(r) : -1;
  }
  return -1;
}

bool ContactUpdate::NeedsRebuild(const ElementArrays& e) {
  if (built_.Size() != e.Size() || rebuilds_ == 0) return true;
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const std::uint32_t p = planes_[k];
    if (!(e.orientation.Get(p).coeffs() == builtPlaneOrientation_[k].coeffs())) return true;
    // A plane's motion within itself changes no distance: keep only its normal component.
    const Eigen::Vector3d n = e.PlaneNormal(p), moved = e.position.Get(p) - built_.Get(p);
    built_.Set(p, built_.Get(p) + moved - moved.dot(n) * n);
  }
  double largest = 0.;
  for (std::size_t i = 0; i < e.Size(); ++i) {
    const double dx = e.position.x[i] - built_.x[i], dy = e.position.y[i] - built_.y[i],
                 dz = e.position.z[i] - built_.z[i];
    largest = std::max(largest, dx * dx + dy * dy + dz * dz);
  }
  return !(largest <= 0.25 * skin_ * skin_); // moved more than half the skin (or NaN)
}

void ContactUpdate::Rebuild(const ElementArrays& e) {
  planes_.clear();
  std::vector<double> sorted;
  for (std::uint32_t i = 0; i < e.Size(); ++i)
    if (e.IsPlane(i)) planes_.push_back(i);
    else sorted.push_back(e.radius[i]);
  candidates_.clear();
  planeCandidates_.clear();
  built_ = e.position;
  builtPlaneOrientation_.clear();
  for (const std::uint32_t p : planes_) builtPlaneOrientation_.push_back(e.orientation.Get(p));
  ++rebuilds_;
  const std::size_t n = sorted.size();
  if (n == 0) return;
  const double meanRadius = std::accumulate(sorted.begin(), sorted.end(), 0.) / double(n);
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double large = 2. * sorted[n / 2];
  double ordinary = 0.;
  std::vector<std::uint32_t> big;
  for (std::uint32_t i = 0; i < e.Size(); ++i) {
    if (e.IsPlane(i)) continue;
    if (e.radius[i] > large) big.push_back(i);
    else ordinary = std::max(ordinary, e.radius[i]);
  }
  skin_ = options_.skin * meanRadius;
  const auto ordinarySphere = [&](std::uint32_t i) { return !e.IsPlane(i) && !(e.radius[i] > large); };
  const auto keep = [&](std::uint32_t i, std::uint32_t j) {
    const double reach = e.radius[i] + e.radius[j] + skin_;
    if ((e.position.Get(j) - e.position.Get(i)).squaredNorm() < reach * reach)
      candidates_.emplace_back(std::min(i, j), std::max(i, j));
  };
  const double cell = 2. * ordinary + skin_;
  grid_.Build(e.position.x, e.position.y, e.position.z, cell);
  grid_.ForEachPair(e.position.x, e.position.y, e.position.z, cell,
                    [&](std::uint32_t i, std::uint32_t j) {
                      if (ordinarySphere(i) && ordinarySphere(j)) keep(i, j);
                    });
  for (std::size_t a = 0; a < big.size(); ++a) {
    const std::uint32_t l = big[a];
    grid_.ForEachNear(e.position.x, e.position.y, e.position.z, e.position.Get(l),
                      e.radius[l] + ordinary + skin_, [&](std::uint32_t j) {
                        if (ordinarySphere(j)) keep(l, j);
                      });
    for (std::size_t b = a + 1; b < big.size(); ++b) keep(l, big[b]);
  }
  std::sort(candidates_.begin(), candidates_.end());
  for (const std::uint32_t p : planes_) {
    const Eigen::Vector3d n = e.PlaneNormal(p), origin = e.position.Get(p);
    for (std::uint32_t s = 0; s < e.Size(); ++s)
      if (!e.IsPlane(s) && (e.position.Get(s) - origin).dot(n) < e.radius[s] + skin_)
        planeCandidates_.emplace_back(p, s);
  }
}

void ContactUpdate::Apply(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  ContactArrays& c = domain.Contacts();
  if (frictional_) { // keep the last contacts' springs (the swap allocates nothing)
    std::swap(firstBefore_, c.first);
    std::swap(secondBefore_, c.second);
    std::swap(shearBefore_, c.shear);
  }
  c.Clear();
  c.lawNames.clear();
  for (const Row& row : rows_) c.lawNames.push_back(row.law);
  if (e.Size() < 2) return;
  MarkSets(domain);
  if (options_.progressiveRupture) ReleaseSeparated(domain);
  const std::vector<double>& release = domain.Bonds().releaseLength;
  if (NeedsRebuild(e)) Rebuild(e);
  const BondArrays& b = domain.Bonds();
  const bool oneLaw = rows_.size() == 1 && sets_.empty();
  const auto add = [&](std::uint32_t i, std::uint32_t j, double overlap,
                       const Eigen::Vector3d& normal) {
    const int row = oneLaw ? (rows_[0].contactLaw ? 0 : -1) : RowOf(i, j);
    if (row < 0) return;
    c.first.push_back(i);
    c.second.push_back(j);
    c.law.push_back(static_cast<std::uint8_t>(row));
    c.overlap.push_back(overlap);
    c.normal.PushBack(normal);
    c.stiffness.push_back(rows_[row].contactLaw->PairConstant(e, i, j));
  };
  for (const auto& [i, j] : candidates_) {
    const Eigen::Vector3d d = e.position.Get(j) - e.position.Get(i);
    const double distance = d.norm();
    double overlap = e.radius[i] + e.radius[j] - distance;
    if (overlap <= 0.) continue;
    const std::uint32_t bond = BondBetween(domain, i, j);
    if (bond != NoBond && !b.broken[bond]) continue;
    if (bond != NoBond && options_.progressiveRupture && release[bond] > 0.)
      overlap = release[bond] - distance; // the spring of Fig 4.7
    if (overlap > 0.) add(i, j, overlap, d / distance);
  }
  for (const auto& [p, s] : planeCandidates_) {
    const Eigen::Vector3d n = e.PlaneNormal(p);
    const double overlap = e.radius[s] - (e.position.Get(s) - e.position.Get(p)).dot(n);
    if (overlap > 0.) add(p, s, overlap, n);
  }
  for (auto* column : {&c.damping, &c.normalForce, &c.tangent}) column->assign(c.Size(), 0.);
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].contactLaw)
      rows_[r].contactLaw->Compute({e, c, static_cast<std::uint8_t>(r), rows_[r].dampingRatio,
                                    domain.timeStep, options_.limitForce},
                                   0, static_cast<long>(c.Size()));
  c.shear.Resize(c.Size());
  c.tangentialForce.Resize(c.Size());
  if (frictional_) {
    CoulombFriction::CarrySprings(e, firstBefore_, secondBefore_, shearBefore_, c);
    CoulombFriction::Apply(e, c, friction_, damping_, options_.tangentialStiffness,
                           domain.timeStep);
  }
  for (std::size_t k = 0; k < c.Size(); ++k) {
    const Eigen::Vector3d f = c.normalForce[k] * c.normal.Get(k);
    e.force.Add(c.first[k], -f);
    e.force.Add(c.second[k], f);
  }
}

} // namespace DEM
