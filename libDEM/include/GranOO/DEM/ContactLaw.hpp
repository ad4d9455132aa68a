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
// Derived::SecantOf (Table 4.3's K* = F / overlap, written without the division) are inline.
template <class Derived> class ContactLawBase : public ContactLaw {
public:
  double Force(double constant, double overlap) const final {
    return Derived::ForceOf(constant, overlap);
  }
  double Stiffness(double constant, double overlap) const final {
    return Derived::StiffnessOf(constant, overlap);
  }
  // One loop over the sphere pairs that also does their friction, and one over the plane
  // pairs, each computing the pair constants (Derived::PairConstant, inlined: no virtual call
  // per contact); the other laws' contacts keep their values.
  void Compute(const ContactPass& pass, long begin, long end) const final {
    const long spheres = std::clamp(pass.planePairsFrom, begin, end);
    if (pass.friction > 0.) Pass<true>(pass, begin, spheres);
    else Pass<false>(pass, begin, spheres);
    Pass<false>(pass, spheres, end, pass.friction > 0.);
  }

private:
  // Contacts go through a pass by tiles: a scalar loop gathers what each contact needs of its
  // two elements into the tile, a vectorised loop does the arithmetic (the square roots and
  // divisions, on which a scalar loop waits), and a scalar loop writes the contacts and adds
  // their forces to the elements.
  static constexpr int TileSize = 128;
  struct Tile {
    long contact[TileSize];
    double n[3][TileSize], closing[TileSize], delta[TileSize], constant[TileSize];
    double inverseMass[TileSize]; // 1/m_i + 1/m_j
    double arm[2][TileSize];      // friction: the lever arms, along +n from the first
    double v[3][TileSize];        // friction: velocity of the second's contact point - first's
    double spring[3][TileSize], tangential[3][TileSize]; // friction: in, out; force out
    double normal[TileSize], stiffness[TileSize], viscous[TileSize];
  };

  // Normal forces and, with Frictional, the sphere pairs' friction; without it the pass zeroes
  // the springs and tangential forces, unless it keeps them for the plane pairs' friction
  // (ComputePlanePairs). The tangential force acts at the contact point, R - delta/2 from each
  // centre along the normal, so that both torques are -a (n x F_t).
  template <bool Frictional>
  void Pass(const ContactPass& pass, long begin, long end, bool keepSprings = false) const {
    Tile tile;
    for (long k = begin; k < end;) {
      const int size = Gather<Frictional>(pass, k, end, tile);
      Evaluate<Frictional>(pass, size, tile);
      Write<Frictional>(pass, size, tile, keepSprings);
    }
  }

  // The tile from contact k on (advanced past it); its size.
  template <bool Frictional>
  int Gather(const ContactPass& pass, long& k, long end, Tile& t) const {
    const Derived& law = static_cast<const Derived&>(*this);
    const ElementArrays& e = pass.elements;
    ContactArrays& c = pass.contacts;
    const ContactKinematics* __restrict el = pass.kinematics;
    int size = 0;
    for (; k < end && size < TileSize; ++k) {
      if (c.law[k] != pass.law) continue;
      const std::uint32_t i = c.first[k], j = c.second[k];
      const ContactKinematics &a = el[i], &b = el[j];
      const double n[3] = {c.normal.x[k], c.normal.y[k], c.normal.z[k]};
      const double delta = c.overlap[k], kc = law.Derived::PairConstant(e, i, j);
      c.stiffness[k] = kc;
      t.contact[size] = k;
      t.delta[size] = delta, t.constant[size] = kc;
      t.inverseMass[size] = a.inverseMass + b.inverseMass; // a plane's 1/m is 0
      t.closing[size] = 0.; // d(overlap)/dt
      for (int d = 0; d < 3; ++d) {
        t.n[d][size] = n[d];
        t.closing[size] += (a.velocity[d] - b.velocity[d]) * n[d];
      }
      if constexpr (Frictional) {
        // v_j + w_j x (aj n) - v_i - w_i x (ai n).
        const double ai = a.radius - 0.5 * delta, aj = -(b.radius - 0.5 * delta);
        t.arm[0][size] = ai, t.arm[1][size] = aj;
        t.v[0][size] = b.velocity[0] - a.velocity[0] +
                       aj * (b.spin[1] * n[2] - b.spin[2] * n[1]) -
                       ai * (a.spin[1] * n[2] - a.spin[2] * n[1]);
        t.v[1][size] = b.velocity[1] - a.velocity[1] +
                       aj * (b.spin[2] * n[0] - b.spin[0] * n[2]) -
                       ai * (a.spin[2] * n[0] - a.spin[0] * n[2]);
        t.v[2][size] = b.velocity[2] - a.velocity[2] +
                       aj * (b.spin[0] * n[1] - b.spin[1] * n[0]) -
                       ai * (a.spin[0] * n[1] - a.spin[1] * n[0]);
        t.spring[0][size] = c.shear.x[k], t.spring[1][size] = c.shear.y[k];
        t.spring[2][size] = c.shear.z[k];
      }
      ++size;
    }
    return size;
  }

  template <bool Frictional> static void Evaluate(const ContactPass& pass, int size, Tile& t) {
    const double alpha = pass.dampingRatio, mu = pass.friction, dt = pass.timeStep;
    const double ratio = pass.tangentialStiffness;
    const bool limit = pass.limitForce;
#pragma omp simd
    for (int q = 0; q < size; ++q) {
      const double kc = t.constant[q], delta = t.delta[q];
      const double elastic = Derived::ForceOf(kc, delta);
      const double reduced = 1. / t.inverseMass[q]; // M
      const double viscous = 2. * alpha * std::sqrt(Derived::SecantOf(kc, delta) * reduced);
      const double force = elastic + viscous * t.closing[q];
      const double repulsion = limit ? std::max(0., force) : force;
      const double stiffness = Derived::StiffnessOf(kc, delta);
      t.normal[q] = repulsion, t.stiffness[q] = stiffness, t.viscous[q] = viscous;
      if constexpr (Frictional) {
        CoulombFriction::Lane l;
        l.nx = t.n[0][q], l.ny = t.n[1][q], l.nz = t.n[2][q];
        l.vx = t.v[0][q], l.vy = t.v[1][q], l.vz = t.v[2][q];
        l.sx = t.spring[0][q], l.sy = t.spring[1][q], l.sz = t.spring[2][q];
        l.dt = dt;
        l.stiffness = ratio * stiffness;
        l.viscosity = 2. * alpha * std::sqrt(l.stiffness * reduced);
        l.limit = mu * std::max(0., repulsion);
        CoulombFriction::Slide(l);
        t.spring[0][q] = l.sx, t.spring[1][q] = l.sy, t.spring[2][q] = l.sz;
        t.tangential[0][q] = l.fx, t.tangential[1][q] = l.fy, t.tangential[2][q] = l.fz;
      }
    }
  }

  template <bool Frictional>
  static void Write(const ContactPass& pass, int size, const Tile& t, bool keepSprings) {
    ContactArrays& c = pass.contacts;
    ContactLoad* __restrict load = pass.load;
    for (int q = 0; q < size; ++q) {
      const long k = t.contact[q];
      const std::uint32_t i = c.first[k], j = c.second[k];
      const double f = t.normal[q];
      c.damping[k] = t.viscous[q], c.normalForce[k] = f, c.tangent[k] = t.stiffness[q];
      double on[3] = {f * t.n[0][q], f * t.n[1][q], f * t.n[2][q]}; // on the second
      if constexpr (Frictional) {
        const double s[3] = {t.spring[0][q], t.spring[1][q], t.spring[2][q]};
        const double g[3] = {t.tangential[0][q], t.tangential[1][q], t.tangential[2][q]};
        const double n[3] = {t.n[0][q], t.n[1][q], t.n[2][q]};
        c.shear.x[k] = s[0], c.shear.y[k] = s[1], c.shear.z[k] = s[2];
        c.tangentialForce.x[k] = g[0], c.tangentialForce.y[k] = g[1];
        c.tangentialForce.z[k] = g[2];
        const double cross[3] = {n[1] * g[2] - n[2] * g[1], n[2] * g[0] - n[0] * g[2],
                                 n[0] * g[1] - n[1] * g[0]};
        for (int d = 0; d < 3; ++d) {
          on[d] += g[d];
          load[i].torque[d] -= t.arm[0][q] * cross[d];
          load[j].torque[d] += t.arm[1][q] * cross[d];
        }
      } else if (!keepSprings) {
        c.shear.x[k] = c.shear.y[k] = c.shear.z[k] = 0.;
        c.tangentialForce.x[k] = c.tangentialForce.y[k] = c.tangentialForce.z[k] = 0.;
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
