#pragma once

#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/ElementArrays.hpp"
#include "GranOO/DEM/LawParameterError.hpp"
#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/Factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace DEM {

// One pass of a contact law over the contacts that carry it (contacts.law[k] == law).
struct ContactPass {
  const ElementArrays& elements;
  ContactArrays& contacts;
  std::uint8_t law;
  double dampingRatio; // alpha of eq 4.8
  double lookAhead;    // dt: the overlap rate uses v + dt a, the predicted v_{n+1}
                       // (docs/decisions.md, "Damping")
  bool limitForce;     // the total force is never attractive (docs/decisions.md "Damping")
};

// A normal contact law between unbonded elements: the extension point for new contact laws,
// registered by name with GRANOO_REGISTER_CONTACT_LAW together with its attributes (which
// ApplyContactLoad then accepts when Law names it, and `granoo plugins` lists).
//
// A law is configured once from its parameters (the values of its declared attributes, in
// order), gives each detected pair its constant (PairConstant, stored in contacts.stiffness),
// and evaluates the elastic normal force and its tangent stiffness as exact scalar functions of
// the overlap (Force, Stiffness). Compute runs the law over its contacts; ContactLawBase
// provides it as one loop with the derived class's force inlined (no virtual call per contact).
class ContactLaw {
public:
  using ParameterError = LawParameterError;

  virtual ~ContactLaw() = default;
  virtual void CheckParameters(const std::vector<double>& parameters) const { (void)parameters; }
  virtual void Configure(const std::vector<double>& parameters) = 0;
  // Whether the configured law reads the moduli of the elements' materials (Material).
  virtual bool UsesMaterials() const { return false; }
  virtual double PairConstant(const ElementArrays& elements, std::uint32_t i,
                              std::uint32_t j) const = 0;
  virtual double Force(double constant, double overlap) const = 0;     // > 0 repulsive, N
  virtual double Stiffness(double constant, double overlap) const = 0; // dF/d(overlap), N/m
  // Writes, for the law's contacts [begin, end), the damping coefficient of eq 4.8
  // c = 2 alpha sqrt(K* M) with Table 4.3's K* = F / overlap (the secant stiffness) and
  // M = ReducedMass, normalForce = F + c d(overlap)/dt (with limitForce, at least 0)
  // and the tangent stiffness.
  virtual void Compute(const ContactPass& pass, long begin, long end) const = 0;

  // Effective modulus of two elastic bodies: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (the
  // standard Hertz form; thesis eq 4.6 prints its inverse, docs/decisions.md).
  static double EffectiveModulus(double e1, double nu1, double e2, double nu2) {
    return 1. / ((1. - nu1 * nu1) / e1 + (1. - nu2 * nu2) / e2);
  }
  // Effective radius: 1/R* = 1/R1 + 1/R2 (a plane has R = infinity: R* = R1), eq 4.7.
  static double EffectiveRadius(double r1, double r2) { return r1 * r2 / (r1 + r2); }
  // R* of elements i and j: EffectiveRadius, or the sphere's radius against a plane (eq 4.7).
  static double PairRadius(const ElementArrays& e, std::uint32_t i, std::uint32_t j) {
    if (e.IsPlane(i)) return e.radius[j];
    if (e.IsPlane(j)) return e.radius[i];
    return EffectiveRadius(e.radius[i], e.radius[j]);
  }
  // E* of the materials of elements i and j (a plane's material included); Util::Error naming
  // the element that has none.
  static double PairModulus(const ElementArrays& e, std::uint32_t i, std::uint32_t j) {
    const Material &a = e.MaterialOf(i), &b = e.MaterialOf(j);
    return EffectiveModulus(a.youngModulus, a.poissonRatio, b.youngModulus, b.poissonRatio);
  }
  // M of Table 4.3: m1 m2 / (m1 + m2), the sphere's mass against a plane (infinite mass).
  static double ReducedMass(double m1, double m2) {
    constexpr double infinite = std::numeric_limits<double>::infinity();
    return m1 == infinite ? m2 : m2 == infinite ? m1 : m1 * m2 / (m1 + m2);
  }
  // Hertz constant (4/3) E* sqrt(R*): F = HertzConstant * delta^1.5 (eq 4.5).
  static double HertzConstant(double effectiveModulus, double effectiveRadius) {
    return 4. / 3. * effectiveModulus * std::sqrt(effectiveRadius);
  }
};

// Compute for a law whose Derived::ForceOf(constant, overlap) and Derived::StiffnessOf are
// inline and vectorisable.
template <class Derived> class ContactLawBase : public ContactLaw {
public:
  double Force(double constant, double overlap) const final {
    return Derived::ForceOf(constant, overlap);
  }
  double Stiffness(double constant, double overlap) const final {
    return Derived::StiffnessOf(constant, overlap);
  }
  // The pair constants first (Derived::PairConstant, inlined: no virtual call per contact),
  // then one vectorisable loop; the other laws' contacts keep their values.
  void Compute(const ContactPass& pass, long begin, long end) const final {
    const ElementArrays& e = pass.elements;
    ContactArrays& c = pass.contacts;
    const Derived& law = static_cast<const Derived&>(*this);
    for (long k = begin; k < end; ++k)
      if (c.law[k] == pass.law) c.stiffness[k] = law.Derived::PairConstant(e, c.first[k], c.second[k]);
    const double h = pass.lookAhead, alpha = pass.dampingRatio;
    const std::uint8_t id = pass.law;
    const bool limit = pass.limitForce;
    const std::uint32_t *__restrict first = c.first.data(), *__restrict second = c.second.data();
    const std::uint8_t* __restrict laws = c.law.data();
    const double *__restrict vx = e.velocity.x.data(), *__restrict vy = e.velocity.y.data(),
                 *__restrict vz = e.velocity.z.data();
    const double *__restrict ax = e.acceleration.x.data(),
                 *__restrict ay = e.acceleration.y.data(),
                 *__restrict az = e.acceleration.z.data();
    const double *__restrict nx = c.normal.x.data(), *__restrict ny = c.normal.y.data(),
                 *__restrict nz = c.normal.z.data();
    const double *__restrict constant = c.stiffness.data(), *__restrict overlap = c.overlap.data();
    const double* __restrict mass = e.mass.data();
    double *__restrict damping = c.damping.data(), *__restrict normalForce = c.normalForce.data(),
           *__restrict tangent = c.tangent.data();
    constexpr double infinite = std::numeric_limits<double>::infinity();
#pragma omp simd
    for (long k = begin; k < end; ++k) {
      const bool mine = laws[k] == id;
      const std::uint32_t i = first[k], j = second[k];
      const double closing = // d(overlap)/dt at the predicted velocities v + dt a
          ((vx[i] + h * ax[i]) - (vx[j] + h * ax[j])) * nx[k] +
          ((vy[i] + h * ay[i]) - (vy[j] + h * ay[j])) * ny[k] +
          ((vz[i] + h * az[i]) - (vz[j] + h * az[j])) * nz[k];
      const double delta = mine ? overlap[k] : 1., kc = mine ? constant[k] : 0.;
      const double elastic = Derived::ForceOf(kc, delta);
      const double mi = mass[i], mj = mass[j]; // ReducedMass, branch-free
      const double reduced = mi == infinite ? mj : mj == infinite ? mi : mi * mj / (mi + mj);
      const double viscous = 2. * alpha * std::sqrt(elastic / delta * reduced);
      const double force = elastic + viscous * closing;
      damping[k] = mine ? viscous : damping[k];
      normalForce[k] = mine ? (limit ? std::max(0., force) : force) : normalForce[k];
      tangent[k] = mine ? Derived::StiffnessOf(kc, delta) : tangent[k];
    }
  }
};

using ContactLawFactory = Util::Factory<ContactLaw>;

// Registers a contact law in ContactLawFactory ("contact law" in messages).
struct ContactLawRegistration {
  explicit ContactLawRegistration(ContactLawFactory::Entry law);
};

} // namespace DEM

#define GRANOO_CONTACT_LAW_CONCAT_(a, b) a##b
#define GRANOO_CONTACT_LAW_CONCAT(a, b) GRANOO_CONTACT_LAW_CONCAT_(a, b)
// GRANOO_REGISTER_CONTACT_LAW(HertzContact, "Hertz", "doc", (attributes))
#define GRANOO_REGISTER_CONTACT_LAW(Class, Name, Doc, Attributes)                                  \
  namespace {                                                                                      \
  const ::DEM::ContactLawRegistration GRANOO_CONTACT_LAW_CONCAT(granooContactLawRegistration_,    \
                                                                __LINE__)(                         \
      {Name, {}, Doc, std::vector<::Util::AttributeSpec> Attributes,                               \
       ::DEM::ContactLawFactory::CreatorOf<Class>()});                                             \
  }
