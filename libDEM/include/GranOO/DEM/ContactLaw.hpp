#pragma once

#include "GranOO/DEM/ContactArrays.hpp"
#include "GranOO/DEM/ContactKinematics.hpp"
#include "GranOO/DEM/ContactLoad.hpp"
#include "GranOO/DEM/CoulombFriction.hpp"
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
  const ContactKinematics* kinematics; // per element: the predicted velocities read
  ContactLoad* load;                   // per element: the forces and torques are added here
  ContactArrays& contacts;
  long planePairsFrom; // the contacts from here on are plane pairs (the sphere pairs first)
  std::uint8_t law;
  double dampingRatio; // alpha of eq 4.8
  bool limitForce;     // the total force is never attractive (docs/decisions.md "Damping")
  double friction;     // Coulomb coefficient mu of the row (0: frictionless)
  double tangentialStiffness; // k_t / k_n (CoulombFriction)
  double timeStep;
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
  // Writes, for the law's contacts [begin, end), the pair constant, the damping coefficient of
  // eq 4.8 c = 2 alpha sqrt(K* M) with Table 4.3's K* = F / overlap (the secant stiffness) and
  // M = ReducedMass, normalForce = F + c d(overlap)/dt (with limitForce, at least 0), the
  // tangent stiffness, and for the sphere pairs the friction (CoulombFriction: spring and
  // tangential force, zero without friction), and adds the forces (and the friction's
  // torques) to pass.load; the plane pairs' friction is CoulombFriction::ComputePlanePairs.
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

// Compute for a law whose Derived::ForceOf(constant, overlap), Derived::StiffnessOf and
// Derived::SecantOf are inline.
template <class Derived> class ContactLawBase : public ContactLaw {
public:
  double Force(double constant, double overlap) const final {
    return Derived::ForceOf(constant, overlap);
  }
  double Stiffness(double constant, double overlap) const final {
    return Derived::StiffnessOf(constant, overlap);
  }
  // Derived::SecantOf(constant, overlap) is Table 4.3's K* = F / overlap, written without the
  // division.
  // One loop over the sphere pairs that also does their friction, and one over the plane
  // pairs, each computing the pair constants (Derived::PairConstant, inlined: no virtual call
  // per contact); the other laws' contacts keep their values. (A scalar loop: vectorised, its
  // gathers cost as much as it saved, docs/performance.md.)
  void Compute(const ContactPass& pass, long begin, long end) const final {
    const long spheres = std::clamp(pass.planePairsFrom, begin, end);
    if (pass.friction > 0.) Pass<true>(pass, begin, spheres);
    else Pass<false>(pass, begin, spheres);
    Pass<false>(pass, spheres, end);
  }

private:
  // Normal forces and, with Frictional, the sphere pairs' friction; without it the pass zeroes
  // the springs and tangential forces of a sphere pair (a plane pair's are
  // ComputePlanePairs'). The tangential force acts at the contact point, R - delta/2 from each
  // centre along the normal, so that both torques are -a (n x F_t).
  template <bool Frictional> void Pass(const ContactPass& pass, long begin, long end) const {
    const Derived& law = static_cast<const Derived&>(*this);
    const ElementArrays& e = pass.elements;
    ContactArrays& c = pass.contacts;
    const double alpha = pass.dampingRatio, mu = pass.friction, dt = pass.timeStep;
    const double ratio = pass.tangentialStiffness;
    const std::uint8_t id = pass.law;
    const bool limit = pass.limitForce;
    const bool spherePairs = begin < end && begin < pass.planePairsFrom;
    const ContactKinematics* __restrict el = pass.kinematics;
    ContactLoad* __restrict load = pass.load;
    const std::uint32_t *__restrict first = c.first.data(), *__restrict second = c.second.data();
    const std::uint8_t* __restrict laws = c.law.data();
    const double *__restrict nx = c.normal.x.data(), *__restrict ny = c.normal.y.data(),
                 *__restrict nz = c.normal.z.data();
    const double* __restrict overlap = c.overlap.data();
    double* __restrict constant = c.stiffness.data();
    double *__restrict damping = c.damping.data(), *__restrict normalForce = c.normalForce.data(),
           *__restrict tangent = c.tangent.data();
    double *__restrict sx = c.shear.x.data(), *__restrict sy = c.shear.y.data(),
           *__restrict sz = c.shear.z.data();
    double *__restrict fx = c.tangentialForce.x.data(),
           *__restrict fy = c.tangentialForce.y.data(),
           *__restrict fz = c.tangentialForce.z.data();
    for (long k = begin; k < end; ++k) {
      if (laws[k] != id) continue;
      const std::uint32_t i = first[k], j = second[k];
      const ContactKinematics &a = el[i], &b = el[j];
      const double n[3] = {nx[k], ny[k], nz[k]};
      const double closing = (a.velocity[0] - b.velocity[0]) * n[0] + // d(overlap)/dt
                             (a.velocity[1] - b.velocity[1]) * n[1] +
                             (a.velocity[2] - b.velocity[2]) * n[2];
      const double delta = overlap[k], kc = law.Derived::PairConstant(e, i, j);
      constant[k] = kc;
      const double elastic = Derived::ForceOf(kc, delta);
      const double reduced = 1. / (a.inverseMass + b.inverseMass); // M, a plane's 1/m is 0
      const double viscous = 2. * alpha * std::sqrt(Derived::SecantOf(kc, delta) * reduced);
      const double force = elastic + viscous * closing;
      const double repulsion = limit ? std::max(0., force) : force;
      const double stiffness = Derived::StiffnessOf(kc, delta);
      damping[k] = viscous, normalForce[k] = repulsion, tangent[k] = stiffness;
      double on[3] = {repulsion * n[0], repulsion * n[1], repulsion * n[2]}; // on the second
      if constexpr (Frictional) {
        // Lever arms along +n from the first; v_j + w_j x (aj n) - v_i - w_i x (ai n).
        const double ai = a.radius - 0.5 * delta, aj = -(b.radius - 0.5 * delta);
        CoulombFriction::Lane l;
        l.nx = n[0], l.ny = n[1], l.nz = n[2];
        l.vx = b.velocity[0] - a.velocity[0] + aj * (b.spin[1] * n[2] - b.spin[2] * n[1]) -
               ai * (a.spin[1] * n[2] - a.spin[2] * n[1]);
        l.vy = b.velocity[1] - a.velocity[1] + aj * (b.spin[2] * n[0] - b.spin[0] * n[2]) -
               ai * (a.spin[2] * n[0] - a.spin[0] * n[2]);
        l.vz = b.velocity[2] - a.velocity[2] + aj * (b.spin[0] * n[1] - b.spin[1] * n[0]) -
               ai * (a.spin[0] * n[1] - a.spin[1] * n[0]);
        l.dt = dt;
        l.sx = sx[k], l.sy = sy[k], l.sz = sz[k];
        l.stiffness = ratio * stiffness;
        l.viscosity = 2. * alpha * std::sqrt(l.stiffness * reduced);
        l.limit = mu * std::max(0., repulsion);
        CoulombFriction::Slide(l);
        sx[k] = l.sx, sy[k] = l.sy, sz[k] = l.sz;
        fx[k] = l.fx, fy[k] = l.fy, fz[k] = l.fz;
        on[0] += l.fx, on[1] += l.fy, on[2] += l.fz;
        const double cross[3] = {n[1] * l.fz - n[2] * l.fy, n[2] * l.fx - n[0] * l.fz,
                                 n[0] * l.fy - n[1] * l.fx};
        for (int d = 0; d < 3; ++d) {
          load[i].torque[d] -= ai * cross[d];
          load[j].torque[d] += aj * cross[d];
        }
      } else if (spherePairs) {
        sx[k] = sy[k] = sz[k] = fx[k] = fy[k] = fz[k] = 0.;
      }
      for (int d = 0; d < 3; ++d) {
        load[i].force[d] -= on[d];
        load[j].force[d] += on[d];
      }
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
