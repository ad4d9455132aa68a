#include "GranOO/DEM/ContactUpdate.hpp"

#include "GranOO/DEM/CoulombFriction.hpp"
#include "GranOO/DEM/ParallelSum.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace DEM {

namespace {

constexpr std::uint32_t NoBond = UINT32_MAX;

// The bond tying i and j, an intact one first; NoBond when there is none.
std::uint32_t BondBetween(const DiscreteDomain::Adjacency& adj, const BondArrays& b,
                          std::uint32_t i, std::uint32_t j) {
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
    if (e.Separation(i, j).norm() >= e.radius[i] + e.radius[j])
      b.releaseLength[k] = 0.;
  }
}

void ResizeFound(ContactArrays& c, std::size_t n) {
  c.first.resize(n), c.second.resize(n), c.law.resize(n), c.overlap.resize(n);
  c.stiffness.resize(n), c.normal.Resize(n);
}

// The columns that the laws' passes write for every contact (the entries kept are overwritten:
// no fill of the whole list each step).
void ResizeResults(ContactArrays& c, std::size_t n) {
  c.damping.resize(n), c.normalForce.resize(n), c.tangent.resize(n);
  c.shear.Resize(n), c.tangentialForce.Resize(n);
}

// Runs loop(reduce) with reduce(axis, d) the component d of a separation reduced to its
// nearest image (branch-free, for vectorised loops; PeriodicBox::Reduce), or d itself in an
// aperiodic domain. Near a contact the image needs no care at half a period (CheckPeriods).
template <class Loop> void WithNearestImage(const PeriodicBox& box, bool periodic, Loop&& loop) {
  if (!periodic) return loop([](int, double d) { return d; });
  double period[3], inverse[3];
  for (int a = 0; a < 3; ++a) period[a] = box.Period(a), inverse[a] = box.InversePeriod(a);
  loop([&](int a, double d) { return d - period[a] * std::nearbyint(d * inverse[a]); });
}

// Sorts pairs (i < j) by (i, j) for elements [0, n): a counting sort on i, then each i's
// few j by insertion; O(pairs + n).
void SortPairs(std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs, std::size_t n,
               std::vector<std::uint32_t>& start,
               std::vector<std::pair<std::uint32_t, std::uint32_t>>& sorted) {
  start.assign(n + 1, 0);
  for (const auto& p : pairs) ++start[p.first + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  sorted.resize(pairs.size());
  for (const auto& p : pairs) sorted[start[p.first]++] = p; // start[i] ends at i + 1's
  for (std::size_t i = 0, begin = 0; i < n; begin = start[i++]) {
    for (std::size_t k = begin + 1; k < start[i]; ++k)
      for (std::size_t m = k; m > begin && sorted[m - 1].second > sorted[m].second; --m)
        std::swap(sorted[m - 1], sorted[m]);
  }
  pairs.swap(sorted);
}

int MaxThreads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int ThisThread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

} // namespace

ContactUpdate::ContactUpdate(const std::string& law, const std::vector<double>& parameters,
                             const Options& options)
    : ContactUpdate(std::vector<ContactPairLaw>{{"Global", "Global", law, parameters, {}, {}}},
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
    lawNames_.push_back(row.law);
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

bool ContactUpdate::NeedsRebuild(const DiscreteDomain& domain) {
  const ElementArrays& e = domain.Elements();
  if (built_.Size() != e.Size() || rebuilds_ == 0 || domain.Removals() != removals_) {
    removals_ = domain.Removals(); // the candidates' indices are stale
    return true;
  }
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const std::uint32_t p = planes_[k];
    if (!(e.orientation.Get(p).coeffs() == builtPlaneOrientation_[k].coeffs())) return true;
    // A plane's motion within itself changes no distance: keep only its normal component.
    const Eigen::Vector3d n = e.PlaneNormal(p), moved = e.position.Get(p) - built_.Get(p);
    built_.Set(p, built_.Get(p) + moved - moved.dot(n) * n);
  }
  double largest = 0., grown = 0.;
  for (std::size_t i = 0; i < e.Size(); ++i) {
    const double dx = e.position.x[i] - built_.x[i], dy = e.position.y[i] - built_.y[i],
                 dz = e.position.z[i] - built_.z[i];
    largest = std::max(largest, dx * dx + dy * dy + dz * dz);
    grown = std::max(grown, e.radius[i] - builtRadius_[i]);
  }
  // Moved, or grew, by more than half the skin (or NaN).
  return !(std::sqrt(largest) + grown <= 0.5 * skin_);
}

// A pair must reach no farther than half a period: one image of each neighbour only.
void ContactUpdate::CheckPeriods(const ElementArrays& e, double reach) {
  for (int a = 0; a < 3; ++a)
    if (e.periodicity.periodic[a] && !(2. * reach <= e.periodicity.length[a]))
      throw Util::Error("contact detection: the period along " +
                            PeriodicBox::AxisName(a) + " (" +
                            std::to_string(e.periodicity.length[a]) +
                            " m) is shorter than twice the reach of a contact (" +
                            std::to_string(reach) + " m)",
                        {}, "make the periodic box larger, or the Verlet skin smaller");
}

void ContactUpdate::Rebuild(const DiscreteDomain& domain) {
  const ElementArrays& e = domain.Elements();
  planes_.clear();
  std::vector<double> sorted;
  for (std::uint32_t i = 0; i < e.Size(); ++i)
    if (e.IsPlane(i)) planes_.push_back(i);
    else sorted.push_back(e.radius[i]);
  candidates_.clear();
  planeCandidates_.clear();
  built_ = e.position;
  builtRadius_ = e.radius;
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
  CheckPeriods(e, 2. * *std::max_element(sorted.begin(), sorted.end()) + skin_);
  const auto ordinarySphere = [&](std::uint32_t i) { return !e.IsPlane(i) && !(e.radius[i] > large); };
  const auto keepInto = [&](std::vector<Pair>& into, std::uint32_t i, std::uint32_t j) {
    const double reach = e.radius[i] + e.radius[j] + skin_;
    if (e.Separation(i, j).squaredNorm() < reach * reach)
      into.emplace_back(std::min(i, j), std::max(i, j));
  };
  const auto keep = [&](std::uint32_t i, std::uint32_t j) { keepInto(candidates_, i, j); };
  const double cell = 2. * ordinary + skin_;
  grid_.Build(e.position.x, e.position.y, e.position.z, cell, e.periodicity);
  // The ordinary pairs by shares of the grid, one per thread, then joined in share order.
  const int threads = static_cast<long>(n) >= ParallelThreshold ? MaxThreads() : 1;
  shares_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int id = ThisThread();
    std::vector<Pair>& share = shares_[id];
    share.clear();
    grid_.ForEachPair(
        e.position.x, e.position.y, e.position.z, cell,
        [&](std::uint32_t i, std::uint32_t j) {
          if (ordinarySphere(i) && ordinarySphere(j)) keepInto(share, i, j);
        },
        id, threads);
  }
  for (const std::vector<Pair>& share : shares_)
    candidates_.insert(candidates_.end(), share.begin(), share.end());
  for (std::size_t a = 0; a < big.size(); ++a) {
    const std::uint32_t l = big[a];
    grid_.ForEachNear(e.position.x, e.position.y, e.position.z, e.position.Get(l),
                      e.radius[l] + ordinary + skin_, [&](std::uint32_t j) {
                        if (ordinarySphere(j)) keep(l, j);
                      });
    for (std::size_t b = a + 1; b < big.size(); ++b) keep(l, big[b]);
  }
  SortPairs(candidates_, e.Size(), sortStart_, sortScratch_);
  // A pair an intact bond ties never touches: left out until the bond breaks (AddBrokenPairs).
  const BondArrays& b = domain.Bonds();
  if (b.Size() > 0)
    candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                     [&](const Pair& p) {
                                       const std::uint32_t k = BondBetween(*adjacency_, b, p.first, p.second);
                                       return k != NoBond && !b.broken[k];
                                     }),
                      candidates_.end());
  brokenKnown_ = b.broken;
  brokenSeen_ = domain.BrokenBondCount();
  for (const std::uint32_t p : planes_) {
    const Eigen::Vector3d n = e.PlaneNormal(p), origin = e.position.Get(p);
    for (std::uint32_t s = 0; s < e.Size(); ++s)
      if (!e.IsPlane(s) && (e.position.Get(s) - origin).dot(n) < e.radius[s] + skin_)
        planeCandidates_.emplace_back(p, s);
  }
}

void ContactUpdate::AddBrokenPairs(const DiscreteDomain& domain) {
  const BondArrays& b = domain.Bonds();
  brokenKnown_.resize(b.Size(), 0);
  for (std::uint32_t k = 0; k < b.Size(); ++k) {
    if (!b.broken[k] || brokenKnown_[k]) continue;
    brokenKnown_[k] = 1;
    const Pair pair(std::min(b.first[k], b.second[k]), std::max(b.first[k], b.second[k]));
    const auto at = std::lower_bound(candidates_.begin(), candidates_.end(), pair);
    if (at == candidates_.end() || *at != pair) candidates_.insert(at, pair);
  }
  brokenSeen_ = domain.BrokenBondCount();
}

void ContactUpdate::Touching(const ElementArrays& e, std::size_t begin, std::size_t end,
                             bool periodic, CollectScratch& scratch) const {
  const std::size_t n = end - begin;
  scratch.margin.resize(n);
  scratch.touching.resize(n);
  const double *__restrict x = e.position.x.data(), *__restrict y = e.position.y.data(),
               *__restrict z = e.position.z.data(), *__restrict radius = e.radius.data();
  const Pair* __restrict pairs = candidates_.data() + begin;
  double* __restrict margin = scratch.margin.data();
  const auto distances = [&](auto reduce) {
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = pairs[k].first, j = pairs[k].second;
      const double dx = reduce(0, x[j] - x[i]), dy = reduce(1, y[j] - y[i]),
                   dz = reduce(2, z[j] - z[i]), reach = radius[i] + radius[j];
      margin[k] = dx * dx + dy * dy + dz * dz - reach * reach;
    }
  };
  WithNearestImage(e.periodicity, periodic, distances);
  std::uint32_t* __restrict touching = scratch.touching.data();
  std::size_t found = 0;
  for (std::size_t k = 0; k < n; ++k) {
    touching[found] = static_cast<std::uint32_t>(k);
    found += margin[k] < 0. ? 1 : 0;
  }
  scratch.touching.resize(found);
}

void ContactUpdate::AddTouching(const ElementArrays& e, std::size_t begin, bool periodic,
                                const CollectScratch& scratch, ContactArrays& out) const {
  const std::size_t at = out.Size(), found = scratch.touching.size();
  ResizeFound(out, at + found);
  const double *__restrict x = e.position.x.data(), *__restrict y = e.position.y.data(),
               *__restrict z = e.position.z.data(), *__restrict radius = e.radius.data();
  const Pair* __restrict pairs = candidates_.data() + begin;
  const std::uint32_t* __restrict touching = scratch.touching.data();
  std::uint32_t *__restrict first = out.first.data() + at, *__restrict second = out.second.data() + at;
  double *__restrict overlap = out.overlap.data() + at, *__restrict nx = out.normal.x.data() + at,
         *__restrict ny = out.normal.y.data() + at, *__restrict nz = out.normal.z.data() + at;
  const auto contacts = [&](auto reduce) {
#pragma omp simd
    for (std::size_t t = 0; t < found; ++t) {
      const std::uint32_t i = pairs[touching[t]].first, j = pairs[touching[t]].second;
      const double dx = reduce(0, x[j] - x[i]), dy = reduce(1, y[j] - y[i]),
                   dz = reduce(2, z[j] - z[i]);
      const double distance = std::sqrt(dx * dx + dy * dy + dz * dz), unit = 1. / distance;
      first[t] = i, second[t] = j, overlap[t] = radius[i] + radius[j] - distance;
      nx[t] = dx * unit, ny[t] = dy * unit, nz[t] = dz * unit;
    }
  };
  WithNearestImage(e.periodicity, periodic, contacts);
  std::fill(out.law.begin() + at, out.law.end(), 0);
  std::fill(out.stiffness.begin() + at, out.stiffness.end(), 0.); // the law's pass sets it
  std::size_t kept = at; // a margin rounded below zero need not overlap: out
  for (std::size_t k = at; k < at + found; ++k) {
    if (!(out.overlap[k] > 0.)) continue;
    if (kept != k) {
      out.first[kept] = out.first[k], out.second[kept] = out.second[k];
      out.overlap[kept] = out.overlap[k];
      for (int a = 0; a < 3; ++a) out.normal.Component(a)[kept] = out.normal.Component(a)[k];
    }
    ++kept;
  }
  ResizeFound(out, kept);
}

void ContactUpdate::Collect(const DiscreteDomain& domain, std::size_t begin, std::size_t end,
                            bool planes, CollectScratch& scratch, ContactArrays& out) const {
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const DiscreteDomain::Adjacency& adjacency = *adjacency_;
  const bool oneLaw = rows_.size() == 1 && sets_.empty();
  const auto add = [&](std::uint32_t i, std::uint32_t j, double overlap,
                       const Eigen::Vector3d& normal) {
    const int row = oneLaw ? (rows_[0].contactLaw ? 0 : -1) : RowOf(i, j);
    if (row < 0) return;
    out.first.push_back(i);
    out.second.push_back(j);
    out.law.push_back(static_cast<std::uint8_t>(row));
    out.overlap.push_back(overlap);
    out.normal.PushBack(normal);
    out.stiffness.push_back(0.); // the law's pass sets the pair's constant
  };
  const double *x = e.position.x.data(), *y = e.position.y.data(), *z = e.position.z.data();
  const double* radius = e.radius.data();
  const PeriodicBox& box = e.periodicity;
  const bool periodic = box.Any(), bonded = b.Size() > 0;
  // First the candidates that touch, in one vectorised pass and a branch-free compaction;
  // then those few, exactly.
  Touching(e, begin, end, periodic, scratch);
  if (!bonded && oneLaw && rows_[0].contactLaw) {
    AddTouching(e, begin, periodic, scratch, out);
  } else {
    for (const std::uint32_t t : scratch.touching) {
      const auto [i, j] = candidates_[begin + t];
      Eigen::Vector3d d(x[j] - x[i], y[j] - y[i], z[j] - z[i]);
      if (periodic) d = box.Nearest(d);
      const double reach = radius[i] + radius[j], squared = d.squaredNorm();
      if (!(squared < reach * reach)) continue; // apart (a release length is shorter still)
      const double distance = std::sqrt(squared);
      double overlap = reach - distance;
      const std::uint32_t bond = bonded ? BondBetween(adjacency, b, i, j) : NoBond;
      if (bond != NoBond && !b.broken[bond]) continue;
      if (bond != NoBond && options_.progressiveRupture && b.releaseLength[bond] > 0.)
        overlap = b.releaseLength[bond] - distance; // the spring of Fig 4.7
      if (overlap > 0.) add(i, j, overlap, d * (1. / distance));
    }
  }
  scratch.planePairs = 0;
  if (!planes) return;
  const std::size_t spherePairs = out.Size();
  for (const auto& [p, s] : planeCandidates_) {
    const Eigen::Vector3d n = e.PlaneNormal(p);
    const double overlap = e.radius[s] - (e.position.Get(s) - e.position.Get(p)).dot(n);
    if (overlap > 0.) add(p, s, overlap, n);
  }
  scratch.planePairs = out.Size() - spherePairs;
}

namespace {

// Static block `id` of `count` over [0, n), the last block doing `extra` more work elsewhere
// (the plane pairs): it gets that much less of [0, n).
std::pair<std::size_t, std::size_t> Block(std::size_t n, int id, int count,
                                          std::size_t extra = 0) {
  const std::size_t chunk = (n + extra + count - 1) / count;
  const std::size_t begin = std::min(n, id * chunk);
  return {begin, id == count - 1 ? n : std::min(n, begin + chunk)};
}

// Appends part's found contacts to c at `at` (columns the detection fills).
void CopyPart(const ContactArrays& part, std::size_t at, ContactArrays& c) {
  std::copy(part.first.begin(), part.first.end(), c.first.begin() + at);
  std::copy(part.second.begin(), part.second.end(), c.second.begin() + at);
  std::copy(part.law.begin(), part.law.end(), c.law.begin() + at);
  std::copy(part.overlap.begin(), part.overlap.end(), c.overlap.begin() + at);
  std::copy(part.stiffness.begin(), part.stiffness.end(), c.stiffness.begin() + at);
  for (int axis = 0; axis < 3; ++axis)
    std::copy(part.normal.Component(axis).begin(), part.normal.Component(axis).end(),
              c.normal.Component(axis).begin() + at);
}

} // namespace

void ContactUpdate::Predict(const DiscreteDomain& domain, std::size_t begin, std::size_t end) {
  const ElementArrays& e = domain.Elements();
  const double h = domain.timeStep;
  for (std::size_t i = begin; i < end; ++i) {
    ContactKinematics& k = kinematics_[i];
    for (int a = 0; a < 3; ++a) {
      k.velocity[a] = e.velocity.Component(a)[i] + h * e.acceleration.Component(a)[i];
      k.spin[a] = e.angularVelocity.Component(a)[i] + h * e.angularAcceleration.Component(a)[i];
    }
    k.radius = e.radius[i], k.inverseMass = 1. / e.mass[i];
  }
}

void ContactUpdate::Evaluate(DiscreteDomain& domain, long begin, long end,
                             std::vector<ContactLoad>& load) {
  ContactArrays& c = domain.Contacts();
  load.assign(domain.ElementCount(), ContactLoad{});
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].contactLaw)
      rows_[r].contactLaw->Compute({domain.Elements(), kinematics_.data(), load.data(), c,
                                    planePairsFrom_, static_cast<std::uint8_t>(r),
                                    rows_[r].dampingRatio, options_.limitForce, friction_[r],
                                    options_.tangentialStiffness, domain.timeStep},
                                   begin, end);
  if (frictional_)
    CoulombFriction::ComputePlanePairs(domain.Elements(), kinematics_.data(), c, friction_,
                                       damping_, options_.tangentialStiffness, domain.timeStep,
                                       std::max(begin, planePairsFrom_), end, load.data());
}

// Adds the blocks' loads to the elements [begin, end), in block order.
void ContactUpdate::AddLoads(ElementArrays& e, std::size_t begin, std::size_t end) const {
  double *fx = e.force.x.data(), *fy = e.force.y.data(), *fz = e.force.z.data();
  double *tx = e.torque.x.data(), *ty = e.torque.y.data(), *tz = e.torque.z.data();
  for (const std::vector<ContactLoad>& block : loads_)
    for (std::size_t i = begin; i < end; ++i) {
      const ContactLoad& l = block[i];
      fx[i] += l.force[0], fy[i] += l.force[1], fz[i] += l.force[2];
      tx[i] += l.torque[0], ty[i] += l.torque[1], tz[i] += l.torque[2];
    }
}

// The forces, serially or (threads > 1) into one load record per element and thread's block,
// then added to the elements in block order: the same sums on every run for a fixed thread
// count.
void ContactUpdate::Apply(DiscreteDomain& domain) {
  ElementArrays& e = domain.Elements();
  ContactArrays& c = domain.Contacts();
  if (frictional_) { // keep the last contacts' springs (the swap allocates nothing)
    std::swap(firstBefore_, c.first);
    std::swap(secondBefore_, c.second);
    std::swap(shearBefore_, c.shear);
  }
  if (c.lawNames != lawNames_) c.lawNames = lawNames_; // no string copies per step
  if (e.Size() < 2) {
    c.Clear();
    return;
  }
  MarkSets(domain);
  if (options_.progressiveRupture) ReleaseSeparated(domain);
  adjacency_ = &domain.GetAdjacency(); // built here, before any thread reads it
  if (NeedsRebuild(domain)) Rebuild(domain);
  else if (domain.BrokenBondCount() != brokenSeen_) AddBrokenPairs(domain);
  kinematics_.resize(e.Size());
  const int threads =
      static_cast<long>(candidates_.size()) >= ParallelThreshold ? MaxThreads() : 1;
  const auto springs = [&](std::size_t begin, std::size_t end) {
    if (frictional_)
      CoulombFriction::CarrySprings(e, firstBefore_, secondBefore_, shearBefore_, c, begin, end);
  };
  scratch_.resize(threads);
  loads_.resize(threads);
  if (threads == 1) {
    ResizeFound(c, 0);
    Collect(domain, 0, candidates_.size(), true, scratch_[0], c);
    planePairsFrom_ = static_cast<long>(c.Size() - scratch_[0].planePairs);
    Predict(domain, 0, e.Size());
    ResizeResults(c, c.Size());
    springs(0, c.Size());
    Evaluate(domain, 0, static_cast<long>(c.Size()), loads_[0]);
    AddLoads(e, 0, e.Size());
    return;
  }
  parts_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    const int id = ThisThread();
    const auto [begin, end] = Block(candidates_.size(), id, threads, planeCandidates_.size());
    ContactArrays& part = parts_[id];
    part.Clear();
    Collect(domain, begin, end, id == threads - 1, scratch_[id], part); // planes last
    const auto [from, to] = Block(e.Size(), id, threads);
    Predict(domain, from, to);
#pragma omp barrier
#pragma omp single
    {
      std::size_t total = 0;
      for (const ContactArrays& p : parts_) total += p.Size();
      planePairsFrom_ = static_cast<long>(total - scratch_[threads - 1].planePairs);
      ResizeFound(c, total);
      ResizeResults(c, total);
    }
    std::size_t at = 0;
    for (int t = 0; t < id; ++t) at += parts_[t].Size();
    CopyPart(part, at, c);
#pragma omp barrier
    // A plane pair's friction (scalar, CoulombFriction::ComputePlanePairs) costs about two
    // sphere pairs'.
    const auto [first, last] =
        Block(c.Size(), id, threads, frictional_ ? c.Size() - planePairsFrom_ : 0);
    springs(first, last); // each block merges with the last contacts on its own
    Evaluate(domain, static_cast<long>(first), static_cast<long>(last), loads_[id]);
#pragma omp barrier
    AddLoads(e, from, to);
  }
}

} // namespace DEM
