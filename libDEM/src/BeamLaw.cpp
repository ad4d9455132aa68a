#include "GranOO/DEM/BeamLaw.hpp"

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <cmath>
#include <string>

namespace DEM {

namespace {

// FailureStress 0 (the default) means "never breaks"; a literal "inf" is not a number to the
// input reader.
const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"YoungModulus", "double", std::nullopt, "Pa", "beam Young's modulus E_mu (> 0)"},
    {"RadiusRatio", "double", std::nullopt, "",
     "dimensionless beam radius r_mu / ((r1 + r2)/2), thesis eq 3.5 (> 0)"},
    {"PoissonRatio", "double", std::nullopt, "",
     "beam Poisson's ratio nu_mu in (-1, 0.5]; it only enters G = E/(2(1+nu)), eq 3.13"},
    {"FailureStress", "double", "0", "Pa",
     "failure threshold sigma_mu_f on the maximum principal stress (eqs 3.21-3.23); "
     "0 = the beams never break"},
};

// Pointers to the arrays the pass reads and writes, restrict-qualified for vectorisation.
struct BeamColumns {
  const double* __restrict px, * __restrict py, * __restrict pz;
  const double* __restrict qw, * __restrict qx, * __restrict qy, * __restrict qz;
  const std::uint32_t* __restrict first, * __restrict second;
  const std::uint8_t* __restrict law, * __restrict broken;
  const double* __restrict a1x, * __restrict a1y, * __restrict a1z;
  const double* __restrict a2x, * __restrict a2y, * __restrict a2z;
  const double* __restrict r1x, * __restrict r1y, * __restrict r1z;
  const double* __restrict r2x, * __restrict r2y, * __restrict r2z;
  const double* __restrict restLength, * __restrict axial, * __restrict bending,
      * __restrict torsion, * __restrict radius, * __restrict failureStress;
  double* __restrict f1x, * __restrict f1y, * __restrict f1z;
  double* __restrict t1x, * __restrict t1y, * __restrict t1z;
  double* __restrict t2x, * __restrict t2y, * __restrict t2z;
  double* __restrict axialForce, * __restrict stressRatio;
  std::uint8_t* __restrict outOfSeries;
};

// Bond i through BeamLaw::Respond<SeriesAngle>. A separate function so that the lane is a
// local of an inlined callee, which the compiler keeps in registers, rather than a local of
// the simd loop, which OpenMP would privatise into memory.
__attribute__((always_inline)) inline BeamLane SeriesLane(const BeamColumns& c, long i,
                                                        double live) {
  const std::uint32_t i1 = c.first[i], i2 = c.second[i];
  BeamLane l;
  l.dx = c.px[i2] - c.px[i1], l.dy = c.py[i2] - c.py[i1], l.dz = c.pz[i2] - c.pz[i1];
  l.w1 = c.qw[i1], l.x1 = c.qx[i1], l.y1 = c.qy[i1], l.z1 = c.qz[i1];
  l.w2 = c.qw[i2], l.x2 = c.qx[i2], l.y2 = c.qy[i2], l.z2 = c.qz[i2];
  l.a1x = c.a1x[i], l.a1y = c.a1y[i], l.a1z = c.a1z[i];
  l.m2x = -c.a2x[i], l.m2y = -c.a2y[i], l.m2z = -c.a2z[i];
  l.r1x = c.r1x[i], l.r1y = c.r1y[i], l.r1z = c.r1z[i];
  l.r2x = c.r2x[i], l.r2y = c.r2y[i], l.r2z = c.r2z[i];
  l.restLength = c.restLength[i];
  // A broken (or foreign) bond gets zero stiffness: every output is then zero.
  l.axial = live * c.axial[i], l.bending = live * c.bending[i], l.torsion = live * c.torsion[i];
  l.radius = c.radius[i];
  BeamLaw::Respond<SeriesAngle>(l);
  return l;
}

// The law's bonds of [begin, end) through BeamLaw::Respond<SeriesAngle>, one vectorisable loop.
// Exclusive: every bond is a beam, so the stores need no mask; otherwise the other laws'
// slots keep their values.
template <bool Exclusive, bool Energy>
void SeriesPass(const BeamColumns& c, std::uint8_t id, long begin, long end, BondEnergy& sum) {
  double eTension = 0., eBending = 0., eTorsion = 0.;
  const double limit2 = SeriesAngle::SineLimit * SeriesAngle::SineLimit;
#pragma omp simd reduction(+ : eTension, eBending, eTorsion)
  for (long i = begin; i < end; ++i) {
    const bool mine = Exclusive || c.law[i] == id;
    const double live = (mine && !c.broken[i]) ? 1. : 0.;
    const BeamLane l = SeriesLane(c, i, live);
    const double out = (l.sine2 >= limit2 || l.cosine <= 0.) ? live : 0.;
    const double threshold = c.failureStress[i]; // <= 0: unbreakable
    const double ratio = (live > 0. && threshold > 0.) ? l.principal / threshold : 0.;
    if (Exclusive) {
      c.outOfSeries[i] = static_cast<std::uint8_t>(out);
      c.f1x[i] = l.f1x, c.f1y[i] = l.f1y, c.f1z[i] = l.f1z;
      c.t1x[i] = l.t1x, c.t1y[i] = l.t1y, c.t1z[i] = l.t1z;
      c.t2x[i] = l.t2x, c.t2y[i] = l.t2y, c.t2z[i] = l.t2z;
      c.axialForce[i] = l.normal, c.stressRatio[i] = ratio;
    } else {
      c.outOfSeries[i] = static_cast<std::uint8_t>(mine ? out : 0.);
      c.f1x[i] = mine ? l.f1x : c.f1x[i], c.f1y[i] = mine ? l.f1y : c.f1y[i];
      c.f1z[i] = mine ? l.f1z : c.f1z[i];
      c.t1x[i] = mine ? l.t1x : c.t1x[i], c.t1y[i] = mine ? l.t1y : c.t1y[i];
      c.t1z[i] = mine ? l.t1z : c.t1z[i];
      c.t2x[i] = mine ? l.t2x : c.t2x[i], c.t2y[i] = mine ? l.t2y : c.t2y[i];
      c.t2z[i] = mine ? l.t2z : c.t2z[i];
      c.axialForce[i] = mine ? l.normal : c.axialForce[i];
      c.stressRatio[i] = mine ? ratio : c.stressRatio[i];
    }
    if constexpr (Energy) {
      const double inSeries = live - out; // the bonds out of series are added by ExactRecompute
      eTension += inSeries * l.eTension;
      eTorsion += inSeries * l.eTorsion;
      eBending += inSeries * l.eBending;
    }
  }
  sum.tension += eTension;
  sum.bending += eBending;
  sum.torsion += eTorsion;
}

BeamResponse ResponseOf(const BeamLane& l) {
  BeamResponse r;
  r.force1 = {l.f1x, l.f1y, l.f1z};
  r.torque1 = {l.t1x, l.t1y, l.t1z};
  r.torque2 = {l.t2x, l.t2y, l.t2z};
  r.theta1 = {l.th1x, l.th1y, l.th1z};
  r.theta2 = {l.th2x, l.th2y, l.th2z};
  r.elongation = l.elongation;
  r.twist = l.twist;
  r.axialForce = l.normal;
  r.principalStress = l.principal;
  return r;
}

} // namespace

GRANOO_REGISTER_BOND_LAW(BeamLaw, "Beam", ({"ConvertBondToBeam3D"}),
                         "Euler-Bernoulli beam clamped at the two element centres, breaking on "
                         "its maximum principal stress (thesis §3.2, eqs 3.21-3.23)",
                         (attributeSpecs))

BeamLaw::BeamLaw()
    : BondLawBase<BeamLaw>({"youngModulus", "poissonRatio", "beamRadius", "failureStress", "axial",
                          "bending", "shear", "torsion"}) {}

BeamResponse BeamLaw::Evaluate(const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1,
                               const Eigen::Vector3d& p2, const Eigen::Quaterniond& q2,
                               const BeamRest& rest, const BeamStiffness& k) {
  BeamLane l;
  l.dx = p2.x() - p1.x(), l.dy = p2.y() - p1.y(), l.dz = p2.z() - p1.z();
  l.w1 = q1.w(), l.x1 = q1.x(), l.y1 = q1.y(), l.z1 = q1.z();
  l.w2 = q2.w(), l.x2 = q2.x(), l.y2 = q2.y(), l.z2 = q2.z();
  l.a1x = rest.axis1.x(), l.a1y = rest.axis1.y(), l.a1z = rest.axis1.z();
  l.m2x = -rest.axis2.x(), l.m2y = -rest.axis2.y(), l.m2z = -rest.axis2.z();
  l.r1x = rest.reference1.x(), l.r1y = rest.reference1.y(), l.r1z = rest.reference1.z();
  l.r2x = rest.reference2.x(), l.r2y = rest.reference2.y(), l.r2z = rest.reference2.z();
  l.restLength = rest.length;
  l.axial = k.axial, l.bending = k.bending, l.torsion = k.torsion, l.radius = k.radius;
  Respond<ExactAngle>(l);
  return ResponseOf(l);
}

BeamLaw::Energy BeamLaw::StrainEnergy(const BeamResponse& r, const BeamStiffness& k) {
  Energy e;
  e.tension = 0.5 * k.axial * r.elongation * r.elongation;
  e.torsion = 0.5 * k.torsion * r.twist * r.twist;
  e.bending =
      k.bending * (r.theta1.squaredNorm() + r.theta1.dot(r.theta2) + r.theta2.squaredNorm());
  return e;
}

BeamStiffness BeamLaw::StiffnessOf(const BondArrays&, std::uint32_t i) const {
  BeamStiffness k;
  k.axial = Column(Axial)[i];
  k.bending = Column(Bending)[i];
  k.shear = Column(Shear)[i];
  k.torsion = Column(Torsion)[i];
  k.radius = Column(Radius)[i];
  const BeamSection s = BeamSection::Of(k.radius);
  k.area = s.area, k.inertia = s.inertia, k.polar = s.polar;
  k.failureStress = Column(FailureStress)[i];
  return k;
}

BeamRest BeamLaw::RestOf(const BondArrays& b, std::uint32_t i) {
  return {b.axis1.Get(i), b.axis2.Get(i), b.reference1.Get(i), b.reference2.Get(i),
          b.restLength[i]};
}

void BeamLaw::CheckParameters(const std::vector<double>& p) const {
  using Util::StringConversion;
  if (!(p[ParamYoungModulus] > 0.))
    throw ParameterError("YoungModulus",
                         "the Young's modulus must be positive, not " +
                             StringConversion::ToText(p[ParamYoungModulus]),
                         "YoungModulus is in Pa: the calibrated silica beams use about 270e9 "
                         "(examples/micro-parameters.json)");
  if (!(p[ParamRadiusRatio] > 0.))
    throw ParameterError("RadiusRatio",
                         "the radius ratio must be positive, not " +
                             StringConversion::ToText(p[ParamRadiusRatio]),
                         "RadiusRatio is the beam radius over the mean radius of its two "
                         "elements (thesis eq 3.5); silica uses about 0.7");
  // 0.5 is allowed: the thesis's parametric study runs nu_mu = 0.5 (Table 3.1) and a beam's G
  // stays finite there; nu <= -1 would make G infinite or negative.
  if (!(p[ParamPoissonRatio] > -1. && p[ParamPoissonRatio] <= 0.5))
    throw ParameterError("PoissonRatio",
                         "the Poisson's ratio must lie in (-1, 0.5], not " +
                             StringConversion::ToText(p[ParamPoissonRatio]),
                         "the thesis fixes nu_mu = 0.3 (thesis §3.4.2)");
  if (!(p[ParamFailureStress] >= 0.))
    throw ParameterError("FailureStress",
                         "the failure stress cannot be negative, not " +
                             StringConversion::ToText(p[ParamFailureStress]),
                         "FailureStress is in Pa (silica: about 300e6); 0 makes the beams "
                         "unbreakable");
}

void BeamLaw::Assign(const ElementArrays& e, BondArrays& b, std::uint32_t i,
                     const std::vector<double>& p) {
  const double meanRadius = 0.5 * (e.radius[b.first[i]] + e.radius[b.second[i]]);
  const double beamRadius = p[ParamRadiusRatio] * meanRadius; // eq 3.5
  const BeamStiffness k = BeamStiffness::From(p[ParamYoungModulus], p[ParamPoissonRatio],
                                              beamRadius, b.restLength[i], p[ParamFailureStress]);
  Column(YoungModulus)[i] = p[ParamYoungModulus];
  Column(PoissonRatio)[i] = p[ParamPoissonRatio];
  Column(Radius)[i] = beamRadius;
  Column(FailureStress)[i] = p[ParamFailureStress];
  Column(Axial)[i] = k.axial;
  Column(Bending)[i] = k.bending;
  Column(Shear)[i] = k.shear;
  Column(Torsion)[i] = k.torsion;
}

void BeamLaw::Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) {
  const ElementArrays& e = pass.elements;
  BondArrays& b = pass.bonds;
  const BeamColumns c{e.position.x.data(),
                      e.position.y.data(),
                      e.position.z.data(),
                      e.orientation.w.data(),
                      e.orientation.x.data(),
                      e.orientation.y.data(),
                      e.orientation.z.data(),
                      b.first.data(),
                      b.second.data(),
                      b.law.data(),
                      b.broken.data(),
                      b.axis1.x.data(),
                      b.axis1.y.data(),
                      b.axis1.z.data(),
                      b.axis2.x.data(),
                      b.axis2.y.data(),
                      b.axis2.z.data(),
                      b.reference1.x.data(),
                      b.reference1.y.data(),
                      b.reference1.z.data(),
                      b.reference2.x.data(),
                      b.reference2.y.data(),
                      b.reference2.z.data(),
                      b.restLength.data(),
                      Column(Axial).data(),
                      Column(Bending).data(),
                      Column(Torsion).data(),
                      Column(Radius).data(),
                      Column(FailureStress).data(),
                      b.force1.x.data(),
                      b.force1.y.data(),
                      b.force1.z.data(),
                      b.torque1.x.data(),
                      b.torque1.y.data(),
                      b.torque1.z.data(),
                      b.torque2.x.data(),
                      b.torque2.y.data(),
                      b.torque2.z.data(),
                      b.axialForce.data(),
                      b.stressRatio.data(),
                      outOfSeries_.data()};
  if (pass.exclusive)
    pass.energy ? SeriesPass<true, true>(c, pass.law, begin, end, energy)
                : SeriesPass<true, false>(c, pass.law, begin, end, energy);
  else
    pass.energy ? SeriesPass<false, true>(c, pass.law, begin, end, energy)
                : SeriesPass<false, false>(c, pass.law, begin, end, energy);
  for (long i = begin; i < end; ++i)
    if (outOfSeries_[i]) ExactRecompute(pass, static_cast<std::uint32_t>(i), energy);
}

// A bond outside the series' range (large rotations), by the exact form.
void BeamLaw::ExactRecompute(const BondPass& pass, std::uint32_t i, BondEnergy& energy) const {
  const ElementArrays& e = pass.elements;
  BondArrays& b = pass.bonds;
  const std::uint32_t i1 = b.first[i], i2 = b.second[i];
  const BeamStiffness k = StiffnessOf(b, i);
  const BeamResponse r = Evaluate(e.position.Get(i1), e.orientation.Get(i1), e.position.Get(i2),
                                  e.orientation.Get(i2), RestOf(b, i), k);
  if (pass.energy) {
    const Energy en = StrainEnergy(r, k);
    energy.tension += en.tension;
    energy.bending += en.bending;
    energy.torsion += en.torsion;
  }
  b.force1.Set(i, r.force1);
  b.torque1.Set(i, r.torque1);
  b.torque2.Set(i, r.torque2);
  b.axialForce[i] = r.axialForce;
  b.stressRatio[i] = k.failureStress > 0. ? r.principalStress / k.failureStress : 0.;
}

BondResponse BeamLaw::Evaluate(const BondArrays& b, std::uint32_t i, const Eigen::Vector3d& p1,
                               const Eigen::Quaterniond& q1, const Eigen::Vector3d& p2,
                               const Eigen::Quaterniond& q2) const {
  const BeamStiffness k = StiffnessOf(b, i);
  const BeamResponse r = Evaluate(p1, q1, p2, q2, RestOf(b, i), k);
  return {r.force1, r.torque1, r.torque2, r.axialForce,
          k.failureStress > 0. ? r.principalStress / k.failureStress : 0.};
}

// shear = 6EI/L^2, bending = 2EI/L: the transverse 12EI/L^3 = 2 shear / L, 4EI/L = 2 bending.
BondStiffness BeamLaw::StableStiffness(const BondArrays& b, std::uint32_t i) const {
  return {std::max(Column(Axial)[i], 2. * Column(Shear)[i] / b.restLength[i]),
          std::max(2. * Column(Bending)[i], Column(Torsion)[i])};
}

} // namespace DEM
