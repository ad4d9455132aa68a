#include "GranOO/DEM/DiscreteDomain.hpp"

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/Bond.hpp"
#include "GranOO/DEM/DiscreteElement.hpp"
#include "GranOO/DEM/Renumbering.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace DEM {

namespace {

// A unit vector orthogonal to unit u, chosen from the coordinate axis least aligned with u.
Eigen::Vector3d OrthogonalUnit(const Eigen::Vector3d& u) {
  Eigen::Index axis;
  u.cwiseAbs().minCoeff(&axis);
  return u.cross(Eigen::Vector3d::Unit(axis)).normalized();
}

std::string KnownIds(const std::vector<std::string>& ids) {
  std::string out = DiscreteDomain::GlobalSetId;
  for (const auto& id : ids)
    out += ", " + id;
  return out;
}

template <class Map> std::vector<std::string> Keys(const Map& m) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : m)
    keys.push_back(k);
  return keys;
}

// "Cylinder-xMin" -> "xMin": the thesis prefixes face sets with the sample's shape.
std::string WithoutShapePrefix(const std::string& id) {
  const auto dash = id.find('-');
  return dash == std::string::npos ? std::string() : id.substr(dash + 1);
}

template <class Set, class Map>
Set FindSet(const Map& sets, const std::string& id, std::size_t count, const char* what) {
  if (id == DiscreteDomain::GlobalSetId) {
    Set all(id);
    for (std::uint32_t i = 0; i < count; ++i)
      all.Add(i);
    return all;
  }
  if (auto it = sets.find(id); it != sets.end()) return it->second;
  if (auto it = sets.find(WithoutShapePrefix(id)); it != sets.end()) return it->second;
  throw Util::Error(std::string("no ") + what + " set '" + id + "' in the sample", {},
                    "known sets: " + KnownIds(Keys(sets)));
}

} // namespace

std::uint32_t DiscreteDomain::AddSphere(const Eigen::Vector3d& position, double radius,
                                        double density, const Eigen::Quaterniond& orientation) {
  if (!(radius > 0.) || !std::isfinite(radius))
    throw Util::Error("element radius must be positive and finite, got " + std::to_string(radius));
  if (!(density > 0.) || !std::isfinite(density))
    throw Util::Error("element density must be positive and finite, got " +
                      std::to_string(density));
  ElementArrays& e = elements_;
  const auto q = orientation.normalized();
  e.position.PushBack(position);
  e.orientation.PushBack(q);
  e.initialPosition.PushBack(position);
  e.initialOrientation.PushBack(q);
  for (Vec3Array* a : {&e.velocity, &e.angularVelocity, &e.acceleration, &e.angularAcceleration,
                       &e.force, &e.torque})
    a->PushBack(Eigen::Vector3d::Zero());
  e.radius.push_back(radius);
  e.density.push_back(0.);
  e.mass.push_back(0.);
  e.inertia.push_back(0.);
  e.material.push_back(0);
  e.shape.push_back(ElementShape::Sphere);
  const auto index = static_cast<std::uint32_t>(e.Size() - 1);
  SetDensity(index, density);
  InvalidateAdjacency();
  return index;
}

std::uint32_t DiscreteDomain::AddPlane(const Eigen::Vector3d& point,
                                       const Eigen::Vector3d& normal) {
  if (!point.allFinite() || !normal.allFinite() || !(normal.norm() > 0.))
    throw Util::Error("a plane needs a finite point and a non-zero finite normal");
  const double infinite = std::numeric_limits<double>::infinity();
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), normal.normalized());
  const std::uint32_t index = AddSphere(point, 1., 1., q);
  ElementArrays& e = elements_;
  e.shape[index] = ElementShape::Plane;
  e.radius[index] = 0.;
  e.density[index] = 0.;
  e.mass[index] = e.inertia[index] = infinite;
  CheckPlaneAcrossPeriods(index);
  return index;
}

// A half-space is periodic only along the axes its boundary contains.
void DiscreteDomain::CheckPlaneAcrossPeriods(std::uint32_t plane) const {
  const PeriodicBox& box = elements_.periodicity;
  const Eigen::Vector3d n = elements_.PlaneNormal(plane);
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a] && std::abs(n[a]) > 1e-12)
      throw Util::Error("plane element " + std::to_string(plane) + " is not periodic along " +
                            PeriodicBox::AxisName(a) +
                            ": its normal has a component along that periodic axis",
                        {}, "a tool or wall of a periodic domain has its normal along a "
                            "non-periodic axis");
}

void DiscreteDomain::SetPeriodicity(const PeriodicBox& box) {
  if (const std::string defect = box.Defect(); !defect.empty())
    throw Util::Error("periodic domain: " + defect);
  const ElementArrays& e = elements_;
  const PeriodicBox previous = e.periodicity;
  elements_.periodicity = box;
  try {
    double largest = 0.;
    for (std::uint32_t i = 0; i < e.Size(); ++i) {
      if (e.IsPlane(i)) CheckPlaneAcrossPeriods(i);
      else largest = std::max(largest, e.radius[i]);
    }
    double longest = 0.;
    for (std::size_t k = 0; k < bonds_.Size(); ++k)
      if (!bonds_.broken[k])
        longest = std::max(longest, e.Separation(bonds_.first[k], bonds_.second[k]).norm());
    for (int a = 0; a < 3; ++a)
      if (box.periodic[a] && !(box.length[a] > std::max(2. * longest, 4. * largest)))
        throw Util::Error("periodic domain: the period along " +
                              PeriodicBox::AxisName(a) + " (" +
                              Util::StringConversion::ToText(box.length[a]) +
                              " m) must exceed twice the longest bond and four times the "
                              "largest radius (" +
                              Util::StringConversion::ToText(std::max(2. * longest,
                                                                      4. * largest)) + " m)",
                          {}, "an element would meet two images of the same neighbour");
  } catch (...) {
    elements_.periodicity = previous;
    throw;
  }
}

std::string Material::Defect() const {
  if (name.empty()) return "a material needs a name";
  if (!(youngModulus > 0.) || !std::isfinite(youngModulus))
    return "the Young's modulus must be positive and finite";
  if (!(poissonRatio > -1. && poissonRatio <= 0.5)) return "the Poisson's ratio must lie in (-1, 0.5]";
  if (!(density > 0.) || !std::isfinite(density)) return "the density must be positive and finite";
  return {};
}

std::uint16_t DiscreteDomain::AddMaterial(const Material& material) {
  if (const std::string defect = material.Defect(); !defect.empty())
    throw Util::Error("material '" + material.name + "': " + defect);
  std::vector<Material>& table = elements_.materials;
  for (std::size_t k = 0; k < table.size(); ++k)
    if (table[k].name == material.name) {
      if (table[k] == material) return static_cast<std::uint16_t>(k + 1);
      throw Util::Error("material '" + material.name + "' is already defined with other values",
                        {}, "give the new material another name");
    }
  if (table.size() >= std::numeric_limits<std::uint16_t>::max())
    throw Util::Error("too many materials in one domain");
  table.push_back(material);
  return static_cast<std::uint16_t>(table.size());
}

void DiscreteDomain::SetMaterial(std::uint32_t index, std::uint16_t id) {
  CheckElementIndex(index, "SetMaterial");
  if (id == 0 || id > elements_.materials.size())
    throw Util::Error("no material of id " + std::to_string(id));
  elements_.material[index] = id;
  if (!elements_.IsPlane(index)) SetDensity(index, elements_.materials[id - 1].density);
}

const Material& ElementArrays::MaterialOf(std::uint32_t i) const {
  if (material[i] == 0 || material[i] > materials.size())
    throw Util::Error("element " + std::to_string(i) + " has no material", {},
                      "give its set a material with the plugin SetMaterial, or give the contact "
                      "law its moduli");
  return materials[material[i] - 1];
}

DiscreteElement DiscreteDomain::Element(std::uint32_t index) {
  return DiscreteElement(*this, index); // checks the index
}

void DiscreteDomain::ThrowIndexError(const char* what, std::uint32_t index, std::size_t count,
                                     const char* call) {
  throw Util::Error(std::string(call) + ": " + what + " index " + std::to_string(index) +
                        " out of range (" + std::to_string(count) + " " + what + "s)",
                    {}, std::string(what) + " indices run from 0 to the count - 1; after " +
                            "RemoveElements, follow the renumbering");
}

void DiscreteDomain::SetDensity(std::uint32_t index, double density) {
  CheckElementIndex(index, "SetDensity");
  if (elements_.IsPlane(index))
    throw Util::Error("element " + std::to_string(index) + " is a plane: its motion is imposed "
                      "and it has no density");
  if (!(density > 0.) || !std::isfinite(density))
    throw Util::Error("density must be positive and finite, got " + std::to_string(density));
  const double r = elements_.radius[index];
  const double mass = density * 4. / 3. * M_PI * r * r * r;
  elements_.density[index] = density;
  elements_.mass[index] = mass;
  elements_.inertia[index] = 0.4 * mass * r * r; // solid sphere: 2/5 m r^2
}

void DiscreteDomain::ResetReferenceState() {
  elements_.initialPosition = elements_.position;
  elements_.initialOrientation = elements_.orientation;
}

std::uint32_t DiscreteDomain::AddBond(std::uint32_t first, std::uint32_t second) {
  if (first >= ElementCount() || second >= ElementCount() || first == second)
    throw Util::Error("a bond needs two distinct existing elements, got " + std::to_string(first) +
                      " and " + std::to_string(second));
  if (elements_.IsPlane(first) || elements_.IsPlane(second))
    throw Util::Error("element " + std::to_string(elements_.IsPlane(first) ? first : second) +
                      " is a plane, which cannot be bonded");
  const Eigen::Vector3d d = elements_.Separation(first, second);
  const double length = d.norm();
  if (!(length > 0.)) throw Util::Error("cannot bond two coincident elements");
  const Eigen::Vector3d u = d / length;
  const Eigen::Vector3d v = OrthogonalUnit(u);
  const Eigen::Quaterniond q1c = elements_.orientation.Get(first).conjugate();
  const Eigen::Quaterniond q2c = elements_.orientation.Get(second).conjugate();

  BondArrays& b = bonds_;
  b.first.push_back(first);
  b.second.push_back(second);
  b.law.push_back(BondLawTable::Plain);
  b.axis1.PushBack(q1c * u);
  b.axis2.PushBack(q2c * (-u));
  b.reference1.PushBack(q1c * v);
  b.reference2.PushBack(q2c * v);
  b.restLength.push_back(length);
  for (auto* a : {&b.axialForce, &b.stressRatio, &b.brokenTime, &b.releaseLength})
    a->push_back(0.);
  for (auto* a : {&b.force1, &b.torque1, &b.torque2, &b.brokenPosition})
    a->PushBack(Eigen::Vector3d::Zero());
  b.broken.push_back(0);
  b.brokenIteration.push_back(-1);
  b.laws.Resize(b.Size());
  InvalidateAdjacency();
  return static_cast<std::uint32_t>(b.Size() - 1);
}

std::size_t DiscreteDomain::BrokenBondCount() const {
  return static_cast<std::size_t>(std::count(bonds_.broken.begin(), bonds_.broken.end(), 1));
}

Bond DiscreteDomain::GetBond(std::uint32_t index) {
  return Bond(*this, index); // checks the index
}

namespace {

// The parameters of a registered law completed by the defaults of its trailing optional
// attributes; too many, or a missing required one, is an error.
std::vector<double> WithDefaults(const std::string& law, const std::vector<double>& given) {
  const std::vector<Util::AttributeSpec>& specs = BondLawFactory::Instance().Get(law).attributes;
  if (given.size() > specs.size())
    throw Util::Error("bond law " + law + " takes " + std::to_string(specs.size()) +
                      " parameters, not " + std::to_string(given.size()));
  std::vector<double> full = given;
  for (std::size_t k = given.size(); k < specs.size(); ++k) {
    if (specs[k].IsRequired())
      throw Util::Error("bond law " + law + ": parameter " + specs[k].name + " is missing");
    full.push_back(*Util::StringConversion::ToDouble(*specs[k].defaultValue));
  }
  return full;
}

} // namespace

void DiscreteDomain::SetBondLaw(std::uint32_t bond, const std::string& law,
                                const std::vector<double>& parameters) {
  CheckBondIndex(bond, "SetBondLaw");
  BondArrays& b = bonds_;
  lawCountsValid_ = false;
  if (law == BondLawTable::PlainName) {
    b.law[bond] = BondLawTable::Plain;
    return;
  }
  const std::uint8_t id = b.laws.Require(law, b.Size());
  BondLaw& target = b.laws.Get(id);
  const std::vector<double> full = WithDefaults(law, parameters);
  try {
    target.CheckParameters(full);
  } catch (const BondLaw::ParameterError& e) {
    throw Util::Error("bond " + std::to_string(bond) + ", law " + law + ": " + e.attribute +
                          ": " + e.what(),
                      {}, e.hint);
  }
  b.law[bond] = id;
  target.Assign(elements_, b, bond, full);
}

const std::vector<std::size_t>& DiscreteDomain::BondLawCounts() {
  if (lawCountsValid_) return lawCounts_;
  lawCounts_.assign(bonds_.laws.Size(), 0);
  for (const std::uint8_t id : bonds_.law) ++lawCounts_[id];
  lawCountsValid_ = true;
  return lawCounts_;
}

void DiscreteDomain::MakeBeam(std::uint32_t bond, double youngModulus, double poissonRatio,
                              double radiusRatio, double failureStress,
                              double bendingSection) {
  SetBondLaw(bond, "Beam",
             {youngModulus, radiusRatio, poissonRatio, failureStress, 0., bendingSection});
}

void DiscreteDomain::MakeSpring(std::uint32_t bond, double stiffness) {
  SetBondLaw(bond, "Spring", {stiffness});
}

void DiscreteDomain::Break(std::uint32_t bond) {
  CheckBondIndex(bond, "Break");
  BondArrays& b = bonds_;
  if (b.broken[bond]) return;
  b.broken[bond] = 1;
  b.brokenIteration[bond] = iteration;
  b.brokenTime[bond] = time;
  const std::uint32_t i = b.first[bond], j = b.second[bond];
  const Eigen::Vector3d d = elements_.Separation(i, j);
  b.brokenPosition.Set(bond, elements_.position.Get(i) + 0.5 * d);
  const double distance = d.norm();
  b.releaseLength[bond] = distance < elements_.radius[i] + elements_.radius[j] ? distance : 0.;
  b.force1.Set(bond, Eigen::Vector3d::Zero());
  b.torque1.Set(bond, Eigen::Vector3d::Zero());
  b.torque2.Set(bond, Eigen::Vector3d::Zero());
  b.axialForce[bond] = 0.;
}

const DiscreteDomain::Adjacency& DiscreteDomain::GetAdjacency() {
  if (adjacencyValid_) return adjacency_;
  const std::size_t n = ElementCount();
  Adjacency& a = adjacency_;
  a.start.assign(n + 1, 0);
  for (std::size_t b = 0; b < BondCount(); ++b) {
    ++a.start[bonds_.first[b] + 1];
    ++a.start[bonds_.second[b] + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
    a.start[i + 1] += a.start[i];
  a.bond.assign(a.start[n], 0);
  a.second.assign(a.start[n], 0);
  std::vector<std::uint32_t> fill(a.start.begin(), a.start.end() - 1);
  for (std::uint32_t b = 0; b < BondCount(); ++b) {
    a.bond[fill[bonds_.first[b]]++] = b;
    a.second[fill[bonds_.second[b]]] = 1;
    a.bond[fill[bonds_.second[b]]++] = b;
  }
  adjacencyValid_ = true;
  return a;
}

void DiscreteDomain::RemoveElements(const std::vector<std::uint32_t>& indices) {
  std::vector<std::uint32_t> newElement(ElementCount(), 0);
  for (auto i : indices) {
    if (i >= ElementCount())
      throw Util::Error("cannot remove missing element " + std::to_string(i));
    newElement[i] = UINT32_MAX;
  }
  std::uint32_t next = 0;
  for (auto& n : newElement)
    n = (n == UINT32_MAX) ? UINT32_MAX : next++;

  std::vector<std::uint32_t> newBond(BondCount());
  next = 0;
  for (std::size_t b = 0; b < BondCount(); ++b) {
    const bool gone =
        newElement[bonds_.first[b]] == UINT32_MAX || newElement[bonds_.second[b]] == UINT32_MAX;
    newBond[b] = gone ? UINT32_MAX : next++;
  }

  ElementArrays& e = elements_;
  for (Vec3Array* a : {&e.position, &e.velocity, &e.angularVelocity, &e.acceleration,
                       &e.angularAcceleration, &e.force, &e.torque, &e.initialPosition})
    KeepIf(*a, newElement);
  KeepIf(e.orientation, newElement);
  KeepIf(e.initialOrientation, newElement);
  KeepIf(e.radius, newElement);
  KeepIf(e.density, newElement);
  KeepIf(e.mass, newElement);
  KeepIf(e.inertia, newElement);
  KeepIf(e.material, newElement);
  KeepIf(e.shape, newElement);

  BondArrays& b = bonds_;
  KeepIf(b.first, newBond);
  KeepIf(b.second, newBond);
  for (auto& i : b.first)
    i = newElement[i];
  for (auto& i : b.second)
    i = newElement[i];
  KeepIf(b.law, newBond);
  b.laws.KeepIf(newBond);
  for (Vec3Array* a : {&b.axis1, &b.axis2, &b.reference1, &b.reference2, &b.force1, &b.torque1,
                       &b.torque2, &b.brokenPosition})
    KeepIf(*a, newBond);
  for (auto* a : {&b.restLength, &b.axialForce, &b.stressRatio, &b.brokenTime, &b.releaseLength})
    KeepIf(*a, newBond);
  KeepIf(b.broken, newBond);
  KeepIf(b.brokenIteration, newBond);

  // The contacts between remaining elements stay, renumbered (their friction springs with
  // them); the next detection refreshes the rest.
  ContactArrays& c = contacts_;
  std::vector<std::uint32_t> newContact(c.Size());
  next = 0;
  for (std::size_t k = 0; k < c.Size(); ++k) {
    const bool gone = newElement[c.first[k]] == UINT32_MAX || newElement[c.second[k]] == UINT32_MAX;
    newContact[k] = gone ? UINT32_MAX : next++;
  }
  KeepIf(c.first, newContact);
  KeepIf(c.second, newContact);
  for (auto* ends : {&c.first, &c.second})
    for (auto& i : *ends) i = newElement[i];
  KeepIf(c.law, newContact);
  for (auto* a : {&c.overlap, &c.stiffness, &c.damping, &c.normalForce, &c.tangent})
    KeepIf(*a, newContact);
  for (Vec3Array* a : {&c.normal, &c.shear, &c.tangentialForce}) KeepIf(*a, newContact);
  for (auto& [id, set] : elementSets_)
    set.Renumber(newElement);
  for (auto& [id, set] : bondSets_)
    set.Renumber(newBond);
  InvalidateAdjacency();
  newElement_ = std::move(newElement);
  newBond_ = std::move(newBond);
  ++removals_;
}

ElementSet& DiscreteDomain::CreateElementSet(const std::string& id) {
  if (id == GlobalSetId || elementSets_.count(id))
    throw Util::Error("element set '" + id + "' already exists");
  return elementSets_.emplace(id, ElementSet(id)).first->second;
}

BondSet& DiscreteDomain::CreateBondSet(const std::string& id) {
  if (id == GlobalSetId || bondSets_.count(id))
    throw Util::Error("bond set '" + id + "' already exists");
  return bondSets_.emplace(id, BondSet(id)).first->second;
}

bool DiscreteDomain::HasElementSet(const std::string& id) const {
  return id == GlobalSetId || elementSets_.count(id) || elementSets_.count(WithoutShapePrefix(id));
}

bool DiscreteDomain::HasBondSet(const std::string& id) const {
  return id == GlobalSetId || bondSets_.count(id) || bondSets_.count(WithoutShapePrefix(id));
}

ElementSet DiscreteDomain::GetElementSet(const std::string& id) const {
  return FindSet<ElementSet>(elementSets_, id, ElementCount(), "element");
}

BondSet DiscreteDomain::GetBondSet(const std::string& id) const {
  return FindSet<BondSet>(bondSets_, id, BondCount(), "bond");
}

ElementSet& DiscreteDomain::ElementSetRef(const std::string& id) {
  auto it = elementSets_.find(id);
  if (it == elementSets_.end())
    throw Util::Error("no element set '" + id + "'", {},
                      "known sets: " + KnownIds(Keys(elementSets_)));
  return it->second;
}

std::vector<std::string> DiscreteDomain::SetsOfElement(std::uint32_t index) const {
  CheckElementIndex(index, "SetsOfElement");
  std::vector<std::string> ids{GlobalSetId};
  for (const auto& [id, set] : elementSets_)
    if (set.Contains(index)) ids.push_back(id);
  return ids;
}

std::vector<std::string> DiscreteDomain::SetsOfBond(std::uint32_t index) const {
  CheckBondIndex(index, "SetsOfBond");
  std::vector<std::string> ids{GlobalSetId};
  for (const auto& [id, set] : bondSets_)
    if (set.Contains(index)) ids.push_back(id);
  return ids;
}

void DiscreteDomain::Clear() { *this = DiscreteDomain(); }

bool DiscreteDomain::operator==(const DiscreteDomain& o) const {
  const ElementArrays &a = elements_, &b = o.elements_;
  const bool sameElements =
      a.position == b.position && a.orientation == b.orientation && a.velocity == b.velocity &&
      a.angularVelocity == b.angularVelocity && a.acceleration == b.acceleration &&
      a.angularAcceleration == b.angularAcceleration && a.initialPosition == b.initialPosition &&
      a.initialOrientation == b.initialOrientation && a.radius == b.radius &&
      a.density == b.density && a.mass == b.mass && a.inertia == b.inertia &&
      a.material == b.material && a.shape == b.shape && a.materials == b.materials &&
      a.periodicity == b.periodicity;
  const BondArrays &c = bonds_, &d = o.bonds_;
  const bool sameBonds =
      c.first == d.first && c.second == d.second && c.law == d.law && c.laws == d.laws &&
      c.axis1 == d.axis1 && c.axis2 == d.axis2 && c.reference1 == d.reference1 &&
      c.reference2 == d.reference2 && c.restLength == d.restLength && c.broken == d.broken &&
      c.brokenIteration == d.brokenIteration && c.brokenTime == d.brokenTime &&
      c.brokenPosition == d.brokenPosition && c.releaseLength == d.releaseLength;
  const ContactArrays &k = contacts_, &l = o.contacts_;
  const bool sameContacts = k.first == l.first && k.second == l.second && k.law == l.law &&
                            k.lawNames == l.lawNames && k.overlap == l.overlap &&
                            k.stiffness == l.stiffness && k.damping == l.damping &&
                            k.normalForce == l.normalForce && k.tangent == l.tangent &&
                            k.normal == l.normal && k.shear == l.shear &&
                            k.tangentialForce == l.tangentialForce;
  return sameElements && sameBonds && sameContacts && elementSets_ == o.elementSets_ &&
         bondSets_ == o.bondSets_ && time == o.time && iteration == o.iteration &&
         timeStep == o.timeStep && linearAccelerationKnown == o.linearAccelerationKnown &&
         angularAccelerationKnown == o.angularAccelerationKnown;
}

} // namespace DEM
