#include "GranOO/DEM/BeamLaw.hpp"

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <array>
#include <cmath>
#include <tuple>
#include <string>
#include <utility>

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
    {"DampingRatio", "double", "0", "",
     "damping ratio alpha of the axial and bending modes, eq 4.8 (thesis: 0.01), in [0, 1)"},
    {"BendingSection", "double", "0", "",
     "where the failure criterion reads the bending moment, in [0, 1]: 0 = mid-span (thesis "
     "eq 3.23), 1 = the ends (the largest moment of the span), between = the two sections "
     "at that fraction of the half-length from the middle (docs/decisions.md)"},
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
      * __restrict torsion, * __restrict radius, * __restrict failureStress,
      * __restrict bendingSection;
  double* __restrict f1x, * __restrict f1y, * __restrict f1z;
  double* __restrict t1x, * __restrict t1y, * __restrict t1z;
  double* __restrict t2x, * __restrict t2y, * __restrict t2z;
  double* __restrict axialForce, * __restrict stressRatio;
  std::uint8_t* __restrict outOfSeries;
  // damping only: the predicted velocities (BeamLaw::Prepare)
  const double* __restrict vx, * __restrict vy, * __restrict vz;
  const double* __restrict wx, * __restrict wy, * __restrict wz;
  const double* __restrict axialDamping, * __restrict bendingDamping; // c_t, c_b per bond
  double period[3], inversePeriod[3]; // periodic domains: 0 along an aperiodic axis
};

// The damping of bond i at the predicted velocities v + dt a of its two ends (BeamLaw::Prepare).
__attribute__((always_inline)) inline BeamDamping DampingLane(const BeamColumns& c, long i,
                                                             double live, const BeamLane& l) {
  const std::uint32_t i1 = c.first[i], i2 = c.second[i];
  BeamDamping d;
  d.ct = live * c.axialDamping[i], d.cb = live * c.bendingDamping[i];
  d.ux = l.ux, d.uy = l.uy, d.uz = l.uz;
  d.dvx = c.vx[i2] - c.vx[i1], d.dvy = c.vy[i2] - c.vy[i1], d.dvz = c.vz[i2] - c.vz[i1];
  d.dwx = c.wx[i2] - c.wx[i1], d.dwy = c.wy[i2] - c.wy[i1], d.dwz = c.wz[i2] - c.wz[i1];
  d.Apply();
  return d;
}

// Adds the damping to the lane's reactions.
__attribute__((always_inline)) inline void AddDamping(const BeamDamping& d, BeamLane& l) {
  l.f1x += d.fx, l.f1y += d.fy, l.f1z += d.fz;
  l.t1x += d.tx, l.t1y += d.ty, l.t1z += d.tz;
  l.t2x -= d.tx, l.t2y -= d.ty, l.t2z -= d.tz;
}

// Bond i through BeamLaw::Respond<SeriesAngle>. A separate function so that the lane is a
// local of an inlined callee, which the compiler keeps in registers, rather than a local of
// the simd loop, which OpenMP would privatise into memory.
template <bool Periodic>
__attribute__((always_inline)) inline BeamLane SeriesLane(const BeamColumns& c, long i,
                                                        double live) {
  const std::uint32_t i1 = c.first[i], i2 = c.second[i];
  BeamLane l;
  l.dx = c.px[i2] - c.px[i1], l.dy = c.py[i2] - c.py[i1], l.dz = c.pz[i2] - c.pz[i1];
  if constexpr (Periodic) { // the nearest image (PeriodicBox::Reduce, branch-free)
    l.dx -= c.period[0] * std::nearbyint(l.dx * c.inversePeriod[0]);
    l.dy -= c.period[1] * std::nearbyint(l.dy * c.inversePeriod[1]);
    l.dz -= c.period[2] * std::nearbyint(l.dz * c.inversePeriod[2]);
  }
  l.w1 = c.qw[i1], l.x1 = c.qx[i1], l.y1 = c.qy[i1], l.z1 = c.qz[i1];
  l.w2 = c.qw[i2], l.x2 = c.qx[i2], l.y2 = c.qy[i2], l.z2 = c.qz[i2];
  l.a1x = c.a1x[i], l.a1y = c.a1y[i], l.a1z = c.a1z[i];
  l.m2x = -c.a2x[i], l.m2y = -c.a2y[i], l.m2z = -c.a2z[i];
  l.r1x = c.r1x[i], l.r1y = c.r1y[i], l.r1z = c.r1z[i];
  l.r2x = c.r2x[i], l.r2y = c.r2y[i], l.r2z = c.r2z[i];
  l.restLength = c.restLength[i];
  // A broken (or foreign) bond gets zero stiffness: every output is then zero.
  l.axial = live * c.axial[i], l.bending = live * c.bending[i], l.torsion = live * c.torsion[i];
  l.radius = c.radius[i], l.section = c.bendingSection[i];
  BeamLaw::Respond<SeriesAngle>(l);
  return l;
}

// The law's bonds of [begin, end) through BeamLaw::Respond<SeriesAngle>, one vectorisable loop.
// Exclusive: every bond is a beam, so the stores need no mask; otherwise the other laws'
// slots keep their values.
// Returns how many bonds it left out of the series' range.
template <bool Exclusive, bool Energy, bool Damped, bool Periodic>
double SeriesPass(const BeamColumns& columns, std::uint8_t id, long begin, long end,
                  BondEnergy& sum) {
  // A local copy: the loop's stores cannot alias it, so its pointers stay in registers. Read
  // through the reference, they are reloaded at every iteration when the compiler does not
  // inline this function, and a loop that loads pointers does not vectorise.
  const BeamColumns c = columns;
  double eTension = 0., eBending = 0., eTorsion = 0., flagged = 0.;
  const double limit2 = SeriesAngle::SineLimit * SeriesAngle::SineLimit;
#pragma omp simd reduction(+ : eTension, eBending, eTorsion, flagged)
  for (long i = begin; i < end; ++i) {
    const bool mine = Exclusive || c.law[i] == id;
    const double live = (mine && !c.broken[i]) ? 1. : 0.;
    BeamLane l = SeriesLane<Periodic>(c, i, live);
    if constexpr (Damped) AddDamping(DampingLane(c, i, live, l), l);
    const double out = (l.sine2 >= limit2 || l.cosine <= 0.) ? live : 0.;
    flagged += out;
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
  return flagged;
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
                           "bending", "shear", "torsion", "dampingRatio", "bendingSection"}) {}

void BeamLaw::Prepare(const BondPass& pass) {
  const std::size_t bondCount = pass.bonds.Size();
  outOfSeries_.resize(bondCount);
  if (Revision() != dampedRevision_) { // a column changed since the last scan
    dampedRevision_ = Revision();
    const double* alpha = std::as_const(*this).Column(DampingRatio).data();
    double largest = 0.; // a max reduction: vectorised, no early exit
#pragma omp simd reduction(max : largest)
    for (std::size_t i = 0; i < bondCount; ++i) largest = std::max(largest, alpha[i]);
    damped_ = largest > 0.;
  }
  if (!damped_) return;
  const ElementArrays& e = pass.elements;
  const auto predict = [&](const Vec3Array& v, const Vec3Array& a, Vec3Array& out) {
    out.Resize(e.Size());
    for (int c = 0; c < 3; ++c) {
      const double* __restrict vc = v.Component(c).data();
      const double* __restrict ac = a.Component(c).data();
      double* __restrict oc = out.Component(c).data();
      const double h = pass.lookAhead;
#pragma omp simd
      for (std::size_t i = 0; i < e.Size(); ++i) oc[i] = vc[i] + h * ac[i];
    }
  };
  predict(e.velocity, e.acceleration, predictedVelocity_);
  predict(e.angularVelocity, e.angularAcceleration, predictedAngularVelocity_);
  UpdateDampingCoefficients(pass);
}

void BeamLaw::UpdateDampingCoefficients(const BondPass& pass) {
  const ElementArrays& e = pass.elements;
  const BondArrays& b = pass.bonds;
  if (Revision() == coefficientRevision_ && axialDamping_.size() == b.Size() &&
      massSeen_ == e.mass && inertiaSeen_ == e.inertia)
    return;
  coefficientRevision_ = Revision();
  massSeen_ = e.mass, inertiaSeen_ = e.inertia;
  axialDamping_.resize(b.Size()), bendingDamping_.resize(b.Size());
  const BeamLaw& law = *this;
  const std::vector<double>& alpha = law.Column(DampingRatio);
  const std::vector<double>& axial = law.Column(Axial);
  const std::vector<double>& bending = law.Column(Bending);
  for (std::size_t i = 0; i < b.Size(); ++i) {
    const std::uint32_t i1 = b.first[i], i2 = b.second[i];
    std::tie(axialDamping_[i], bendingDamping_[i]) = BeamDamping::Coefficients(
        alpha[i], axial[i], bending[i], e.mass[i1], e.mass[i2], e.inertia[i1], e.inertia[i2]);
  }
}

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
  l.section = k.bendingSection;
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
  k.bendingSection = Column(BendingSection)[i];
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
  if (!(p[ParamDampingRatio] >= 0. && p[ParamDampingRatio] < 1.))
    throw ParameterError("DampingRatio",
                         "the damping ratio must lie in [0, 1), not " +
                             StringConversion::ToText(p[ParamDampingRatio]),
                         "a fraction of the critical damping: the thesis uses 0.01 for beams");
  if (!(p[ParamBendingSection] >= 0. && p[ParamBendingSection] <= 1.))
    throw ParameterError("BendingSection",
                         "the bending section must lie in [0, 1], not " +
                             StringConversion::ToText(p[ParamBendingSection]),
                         "0 reads the bending moment at mid-span (the thesis), 1 at the ends");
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
  Column(DampingRatio)[i] = p[ParamDampingRatio];
  Column(BendingSection)[i] = p[ParamBendingSection];
}

double BeamLaw::Derive(std::size_t column, const BondArrays& b, std::uint32_t i) const {
  const BeamStiffness k = BeamStiffness::From(Column(YoungModulus)[i], Column(PoissonRatio)[i],
                                              Column(Radius)[i], b.restLength[i],
                                              Column(FailureStress)[i]);
  switch (column) {
  case Axial: return k.axial;
  case Bending: return k.bending;
  case Shear: return k.shear;
  case Torsion: return k.torsion;
  default: return BondLaw::Derive(column, b, i);
  }
}

namespace {

BeamColumns ColumnsOf(const BondPass& pass, const BeamLaw& law, std::uint8_t* outOfSeries,
                      const Vec3Array& predicted, const Vec3Array& predictedAngular,
                      const std::vector<double>& axialDamping,
                      const std::vector<double>& bendingDamping) {
  const ElementArrays& e = pass.elements;
  BondArrays& b = pass.bonds;
  BeamColumns c;
  c.px = e.position.x.data(), c.py = e.position.y.data(), c.pz = e.position.z.data();
  c.qw = e.orientation.w.data(), c.qx = e.orientation.x.data();
  c.qy = e.orientation.y.data(), c.qz = e.orientation.z.data();
  c.first = b.first.data(), c.second = b.second.data();
  c.law = b.law.data(), c.broken = b.broken.data();
  c.a1x = b.axis1.x.data(), c.a1y = b.axis1.y.data(), c.a1z = b.axis1.z.data();
  c.a2x = b.axis2.x.data(), c.a2y = b.axis2.y.data(), c.a2z = b.axis2.z.data();
  c.r1x = b.reference1.x.data(), c.r1y = b.reference1.y.data(), c.r1z = b.reference1.z.data();
  c.r2x = b.reference2.x.data(), c.r2y = b.reference2.y.data(), c.r2z = b.reference2.z.data();
  c.restLength = b.restLength.data();
  c.axial = law.Column(BeamLaw::Axial).data(), c.bending = law.Column(BeamLaw::Bending).data();
  c.torsion = law.Column(BeamLaw::Torsion).data(), c.radius = law.Column(BeamLaw::Radius).data();
  c.failureStress = law.Column(BeamLaw::FailureStress).data();
  c.bendingSection = law.Column(BeamLaw::BendingSection).data();
  c.f1x = b.force1.x.data(), c.f1y = b.force1.y.data(), c.f1z = b.force1.z.data();
  c.t1x = b.torque1.x.data(), c.t1y = b.torque1.y.data(), c.t1z = b.torque1.z.data();
  c.t2x = b.torque2.x.data(), c.t2y = b.torque2.y.data(), c.t2z = b.torque2.z.data();
  c.axialForce = b.axialForce.data(), c.stressRatio = b.stressRatio.data();
  c.outOfSeries = outOfSeries;
  c.vx = predicted.x.data(), c.vy = predicted.y.data(), c.vz = predicted.z.data();
  c.wx = predictedAngular.x.data(), c.wy = predictedAngular.y.data();
  c.wz = predictedAngular.z.data();
  c.axialDamping = axialDamping.data(), c.bendingDamping = bendingDamping.data();
  for (int a = 0; a < 3; ++a) {
    c.period[a] = e.periodicity.Period(a);
    c.inversePeriod[a] = e.periodicity.InversePeriod(a);
  }
  return c;
}

// SeriesPass with its four flags (exclusive, energy, damped, periodic) known at run time.
template <bool... Flags>
double Dispatch(const BeamColumns& c, std::uint8_t id, long begin, long end, BondEnergy& sum,
                const std::array<bool, 4>& flags) {
  if constexpr (sizeof...(Flags) == 4) {
    return SeriesPass<Flags...>(c, id, begin, end, sum);
  } else {
    return flags[sizeof...(Flags)] ? Dispatch<Flags..., true>(c, id, begin, end, sum, flags)
                                   : Dispatch<Flags..., false>(c, id, begin, end, sum, flags);
  }
}

} // namespace

void BeamLaw::Compute(const BondPass& pass, long begin, long end, BondEnergy& energy) {
  const BeamColumns c = ColumnsOf(pass, *this, outOfSeries_.data(), predictedVelocity_,
                                  predictedAngularVelocity_, axialDamping_, bendingDamping_);
  const std::array<bool, 4> flags = {pass.exclusive, pass.energy, damped_,
                                     pass.elements.periodicity.Any()};
  if (Dispatch<>(c, pass.law, begin, end, energy, flags) == 0.)
    return; // the usual case: every rotation within the series' range
  for (long i = begin; i < end; ++i)
    if (outOfSeries_[i]) ExactRecompute(pass, static_cast<std::uint32_t>(i), energy);
}

// A bond outside the series' range (large rotations), by the exact form.
void BeamLaw::ExactRecompute(const BondPass& pass, std::uint32_t i, BondEnergy& energy) const {
  const ElementArrays& e = pass.elements;
  BondArrays& b = pass.bonds;
  const std::uint32_t i1 = b.first[i], i2 = b.second[i];
  const BeamStiffness k = StiffnessOf(b, i);
  const Eigen::Vector3d p1 = e.position.Get(i1), d = e.Separation(i1, i2);
  const BeamResponse r =
      Evaluate(p1, e.orientation.Get(i1), p1 + d, e.orientation.Get(i2), RestOf(b, i), k);
  if (pass.energy) {
    const Energy en = StrainEnergy(r, k);
    energy.tension += en.tension;
    energy.bending += en.bending;
    energy.torsion += en.torsion;
  }
  BeamLane l;
  l.f1x = r.force1.x(), l.f1y = r.force1.y(), l.f1z = r.force1.z();
  l.t1x = r.torque1.x(), l.t1y = r.torque1.y(), l.t1z = r.torque1.z();
  l.t2x = r.torque2.x(), l.t2y = r.torque2.y(), l.t2z = r.torque2.z();
  if (damped_) {
    const Eigen::Vector3d u = d.normalized();
    l.ux = u.x(), l.uy = u.y(), l.uz = u.z();
    AddDamping(DampingLane(ColumnsOf(pass, *this, nullptr, predictedVelocity_,
                                     predictedAngularVelocity_, axialDamping_, bendingDamping_),
                           i, 1., l),
               l);
  }
  b.force1.Set(i, {l.f1x, l.f1y, l.f1z});
  b.torque1.Set(i, {l.t1x, l.t1y, l.t1z});
  b.torque2.Set(i, {l.t2x, l.t2y, l.t2z});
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
