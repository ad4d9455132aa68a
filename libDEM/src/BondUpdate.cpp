#include "GranOO/DEM/BondUpdate.hpp"

#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/ParallelSum.hpp"

#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace DEM {

namespace {

int ThreadCount() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int ThreadId() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

struct alignas(64) EnergySum {
  double tension = 0., bending = 0., torsion = 0., spring = 0.;
};

// Small-angle branch of RotationMath::AngleOverSine, as a branch-free polynomial in s^2 for the
// vectorised loop; bonds outside its range (s >= 1e-2 or cos <= 0) are flagged and recomputed
// exactly by the scalar BeamLaw afterwards.
constexpr double SeriesLimit = 1e-2;
inline double AngleOverSineSeries(double s2) {
  return 1. + s2 * (1. / 6. + s2 * (3. / 40. + s2 * (5. / 112. + s2 * (35. / 1152.))));
}

// Pointers to the arrays used by the beam kernel, restrict-qualified for vectorisation.
struct BeamKernelData {
  const double* __restrict px, * __restrict py, * __restrict pz;
  const double* __restrict qw, * __restrict qx, * __restrict qy, * __restrict qz;
  const std::uint32_t* __restrict first, * __restrict second;
  const BondKind* __restrict kind;
  const std::uint8_t* __restrict broken;
  const double* __restrict a1x, * __restrict a1y, * __restrict a1z;
  const double* __restrict a2x, * __restrict a2y, * __restrict a2z;
  const double* __restrict r1x, * __restrict r1y, * __restrict r1z;
  const double* __restrict r2x, * __restrict r2y, * __restrict r2z;
  const double* __restrict restLength, * __restrict axial, * __restrict bending, * __restrict torsion;
  const double* __restrict beamRadius, * __restrict failureStress;
  double* __restrict f1x, * __restrict f1y, * __restrict f1z;
  double* __restrict t1x, * __restrict t1y, * __restrict t1z;
  double* __restrict t2x, * __restrict t2y, * __restrict t2z;
  double* __restrict axialForce, * __restrict stressRatio;
  std::uint8_t* __restrict needsExact;

  BeamKernelData(const ElementArrays& e, BondArrays& b, std::vector<std::uint8_t>& flags)
      : px(e.position.x.data()), py(e.position.y.data()), pz(e.position.z.data()),
        qw(e.orientation.w.data()), qx(e.orientation.x.data()), qy(e.orientation.y.data()),
        qz(e.orientation.z.data()), first(b.first.data()), second(b.second.data()),
        kind(b.kind.data()), broken(b.broken.data()), a1x(b.axis1.x.data()), a1y(b.axis1.y.data()),
        a1z(b.axis1.z.data()), a2x(b.axis2.x.data()), a2y(b.axis2.y.data()), a2z(b.axis2.z.data()),
        r1x(b.reference1.x.data()), r1y(b.reference1.y.data()), r1z(b.reference1.z.data()),
        r2x(b.reference2.x.data()), r2y(b.reference2.y.data()), r2z(b.reference2.z.data()),
        restLength(b.restLength.data()), axial(b.axial.data()), bending(b.bending.data()),
        torsion(b.torsion.data()), beamRadius(b.beamRadius.data()),
        failureStress(b.failureStress.data()), f1x(b.force1.x.data()), f1y(b.force1.y.data()),
        f1z(b.force1.z.data()), t1x(b.torque1.x.data()), t1y(b.torque1.y.data()),
        t1z(b.torque1.z.data()), t2x(b.torque2.x.data()), t2y(b.torque2.y.data()),
        t2z(b.torque2.z.data()), axialForce(b.axialForce.data()), stressRatio(b.stressRatio.data()),
        needsExact(flags.data()) {}
};

// v' = q v q^-1 for a unit quaternion (w, x, y, z), written out: t = 2 (q_v x v),
// v' = v + w t + q_v x t.
#define GRANOO_ROTATE(w, x, y, z, vx, vy, vz, ox, oy, oz)                                          \
  {                                                                                                \
    const double tx_ = 2. * ((y) * (vz) - (z) * (vy));                                             \
    const double ty_ = 2. * ((z) * (vx) - (x) * (vz));                                             \
    const double tz_ = 2. * ((x) * (vy) - (y) * (vx));                                             \
    ox = (vx) + (w)*tx_ + ((y)*tz_ - (z)*ty_);                                                     \
    oy = (vy) + (w)*ty_ + ((z)*tx_ - (x)*tz_);                                                     \
    oz = (vz) + (w)*tz_ + ((x)*ty_ - (y)*tx_);                                                     \
  }

// The beam law of BeamLaw::Evaluate (SPEC eq C.31 with the kinematics documented there) for
// bonds [begin, end), as one vectorisable loop over the structure of arrays.
template <bool Energy>
void BeamKernel(const BeamKernelData& k, long begin, long end, EnergySum& sum) {
  // Local restrict copies: the stores below could otherwise alias the struct k itself, which
  // makes the compiler reload every pointer each iteration and keep the scalar loop.
  const double* __restrict const px_ = k.px;
  const double* __restrict const py_ = k.py;
  const double* __restrict const pz_ = k.pz;
  const double* __restrict const qw_ = k.qw;
  const double* __restrict const qx_ = k.qx;
  const double* __restrict const qy_ = k.qy;
  const double* __restrict const qz_ = k.qz;
  const std::uint32_t* __restrict const first_ = k.first;
  const std::uint32_t* __restrict const second_ = k.second;
  // Read as bytes: the vectoriser has no vector type for the enum itself.
  const std::uint8_t* __restrict const kind_ = reinterpret_cast<const std::uint8_t*>(k.kind);
  const std::uint8_t* __restrict const broken_ = k.broken;
  const double* __restrict const a1x_ = k.a1x;
  const double* __restrict const a1y_ = k.a1y;
  const double* __restrict const a1z_ = k.a1z;
  const double* __restrict const a2x_ = k.a2x;
  const double* __restrict const a2y_ = k.a2y;
  const double* __restrict const a2z_ = k.a2z;
  const double* __restrict const r1x_ = k.r1x;
  const double* __restrict const r1y_ = k.r1y;
  const double* __restrict const r1z_ = k.r1z;
  const double* __restrict const r2x_ = k.r2x;
  const double* __restrict const r2y_ = k.r2y;
  const double* __restrict const r2z_ = k.r2z;
  const double* __restrict const restLength_ = k.restLength;
  const double* __restrict const axial_ = k.axial;
  const double* __restrict const bending_ = k.bending;
  const double* __restrict const torsion_ = k.torsion;
  const double* __restrict const beamRadius_ = k.beamRadius;
  const double* __restrict const failureStress_ = k.failureStress;
  double* __restrict const f1x_ = k.f1x;
  double* __restrict const f1y_ = k.f1y;
  double* __restrict const f1z_ = k.f1z;
  double* __restrict const t1x_ = k.t1x;
  double* __restrict const t1y_ = k.t1y;
  double* __restrict const t1z_ = k.t1z;
  double* __restrict const t2x_ = k.t2x;
  double* __restrict const t2y_ = k.t2y;
  double* __restrict const t2z_ = k.t2z;
  double* __restrict const axialForce_ = k.axialForce;
  double* __restrict const stressRatio_ = k.stressRatio;
  std::uint8_t* __restrict const needsExact_ = k.needsExact;
  double eTension = 0., eBending = 0., eTorsion = 0.;
#pragma omp simd reduction(+ : eTension, eBending, eTorsion)
  for (long i = begin; i < end; ++i) {
    const double live =
        (kind_[i] == static_cast<std::uint8_t>(BondKind::Beam) && !broken_[i]) ? 1. : 0.;
    const std::uint32_t i1 = first_[i], i2 = second_[i];
    const double dx = px_[i2] - px_[i1], dy = py_[i2] - py_[i1], dz = pz_[i2] - pz_[i1];
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double invLength = 1. / length;
    const double ux = dx * invLength, uy = dy * invLength, uz = dz * invLength;
    const double w1 = qw_[i1], x1 = qx_[i1], y1 = qy_[i1], z1 = qz_[i1];
    const double w2 = qw_[i2], x2 = qx_[i2], y2 = qy_[i2], z2 = qz_[i2];
    double a1x, a1y, a1z, a2x, a2y, a2z, e1x, e1y, e1z, e2x, e2y, e2z;
    GRANOO_ROTATE(w1, x1, y1, z1, a1x_[i], a1y_[i], a1z_[i], a1x, a1y, a1z);
    GRANOO_ROTATE(w2, x2, y2, z2, -a2x_[i], -a2y_[i], -a2z_[i], a2x, a2y, a2z);
    GRANOO_ROTATE(w1, x1, y1, z1, r1x_[i], r1y_[i], r1z_[i], e1x, e1y, e1z);
    GRANOO_ROTATE(w2, x2, y2, z2, r2x_[i], r2y_[i], r2z_[i], e2x, e2y, e2z);
    // Bending rotations: rotation vectors of the shortest arcs u -> a1 and u -> a2.
    const double c1x = uy * a1z - uz * a1y, c1y = uz * a1x - ux * a1z, c1z = ux * a1y - uy * a1x;
    const double c2x = uy * a2z - uz * a2y, c2y = uz * a2x - ux * a2z, c2z = ux * a2y - uy * a2x;
    const double s1 = c1x * c1x + c1y * c1y + c1z * c1z, s2 = c2x * c2x + c2y * c2y + c2z * c2z;
    const double cos1 = ux * a1x + uy * a1y + uz * a1z, cos2 = ux * a2x + uy * a2y + uz * a2z;
    const double g1 = AngleOverSineSeries(s1), g2 = AngleOverSineSeries(s2);
    const double th1x = c1x * g1, th1y = c1y * g1, th1z = c1z * g1;
    const double th2x = c2x * g2, th2y = c2y * g2, th2z = c2z * g2;
    // Twist: reference directions carried onto the plane orthogonal to u, signed angle about u.
    const double h1 = (ux * e1x + uy * e1y + uz * e1z) / (1. + cos1);
    const double h2 = (ux * e2x + uy * e2y + uz * e2z) / (1. + cos2);
    const double g1x = e1x - h1 * (a1x + ux), g1y = e1y - h1 * (a1y + uy),
                 g1z = e1z - h1 * (a1z + uz);
    const double g2x = e2x - h2 * (a2x + ux), g2y = e2y - h2 * (a2y + uy),
                 g2z = e2z - h2 * (a2z + uz);
    const double sinTwist = ux * (g1y * g2z - g1z * g2y) + uy * (g1z * g2x - g1x * g2z) +
                            uz * (g1x * g2y - g1y * g2x);
    const double cosTwist = g1x * g2x + g1y * g2y + g1z * g2z;
    const double twist = sinTwist * AngleOverSineSeries(sinTwist * sinTwist);
    // Largest squared sine and smallest cosine decide (max/min vectorise; a chain of || does not).
    const double sine2 = std::max(std::max(s1, s2), sinTwist * sinTwist);
    const double cosine = std::min(std::min(cos1, cos2), cosTwist);
    const double outOfSeries = (sine2 >= SeriesLimit * SeriesLimit || cosine <= 0.) ? live : 0.;
    needsExact_[i] = static_cast<std::uint8_t>(outOfSeries);
    // Reactions, SPEC eq C.31 (see BeamLaw::Evaluate).
    const double elongation = length - restLength_[i];
    const double normal = live * axial_[i] * elongation;
    const double kb = live * bending_[i], kt = live * torsion_[i];
    const double shear = 3. * kb * invLength;
    const double sx = th1x + th2x, sy = th1y + th2y, sz = th1z + th2z;
    f1x_[i] = normal * ux + shear * (uy * sz - uz * sy);
    f1y_[i] = normal * uy + shear * (uz * sx - ux * sz);
    f1z_[i] = normal * uz + shear * (ux * sy - uy * sx);
    const double mt = kt * twist;
    t1x_[i] = mt * ux - kb * (th2x + 2. * th1x);
    t1y_[i] = mt * uy - kb * (th2y + 2. * th1y);
    t1z_[i] = mt * uz - kb * (th2z + 2. * th1z);
    t2x_[i] = -mt * ux - kb * (2. * th2x + th1x);
    t2y_[i] = -mt * uy - kb * (2. * th2y + th1y);
    t2z_[i] = -mt * uz - kb * (2. * th2z + th1z);
    axialForce_[i] = normal;
    // Maximum principal stress at mid-span, SPEC eqs 3.21-3.23 (BeamLaw::PrincipalStress).
    const double r = beamRadius_[i];
    const double area = M_PI * r * r, inertia = 0.25 * area * r * r;
    const double dtx = th2x - th1x, dty = th2y - th1y, dtz = th2z - th1z;
    const double midMoment = 0.5 * kb * std::sqrt(dtx * dtx + dty * dty + dtz * dtz);
    const double sigma = (midMoment * r / inertia + normal / area) * live;
    const double tau = std::abs(mt) * r / (2. * inertia) * live;
    const double principal = 0.5 * (sigma + std::sqrt(sigma * sigma + 4. * tau * tau));
    // A threshold <= 0 means unbreakable (ConvertBondToBeam's default).
    const double threshold = failureStress_[i];
    stressRatio_[i] = (live > 0. && threshold > 0.) ? principal / threshold : 0.;
    if constexpr (Energy) {
      const double inSeries = 1. - outOfSeries; // flagged bonds are added by ExactBeam
      eTension += inSeries * 0.5 * normal * elongation;
      eTorsion += inSeries * 0.5 * mt * twist;
      eBending += inSeries * kb *
                  (th1x * th1x + th1y * th1y + th1z * th1z + th1x * th2x + th1y * th2y +
                   th1z * th2z + th2x * th2x + th2y * th2y + th2z * th2z);
    }
  }
  sum.tension += eTension;
  sum.bending += eBending;
  sum.torsion += eTorsion;
}
#undef GRANOO_ROTATE

// Exact scalar evaluation of one beam (large rotations, outside the kernel's series range).
void ExactBeam(DiscreteDomain& domain, std::uint32_t i, bool energy, EnergySum& sum) {
  const ElementArrays& e = domain.Elements();
  BondArrays& b = domain.Bonds();
  const std::uint32_t i1 = b.first[i], i2 = b.second[i];
  const BeamRest rest = BondUpdate::RestOf(b, i);
  const BeamStiffness k = BondUpdate::StiffnessOf(b, i);
  const BeamResponse r = BeamLaw::Evaluate(e.position.Get(i1), e.orientation.Get(i1),
                                           e.position.Get(i2), e.orientation.Get(i2), rest, k);
  if (energy) { // the kernel left this bond's energy out
    const BeamLaw::Energy en = BeamLaw::StrainEnergy(r, k);
    sum.tension += en.tension;
    sum.bending += en.bending;
    sum.torsion += en.torsion;
  }
  b.force1.Set(i, r.force1);
  b.torque1.Set(i, r.torque1);
  b.torque2.Set(i, r.torque2);
  b.axialForce[i] = r.axialForce;
  b.stressRatio[i] = k.failureStress > 0. ? BeamLaw::PrincipalStress(r, k) / k.failureStress : 0.;
}

void SpringBonds(DiscreteDomain& domain, bool energy, EnergySum& sum) {
  const ElementArrays& e = domain.Elements();
  BondArrays& b = domain.Bonds();
  for (std::uint32_t i = 0; i < b.Size(); ++i) {
    if (b.kind[i] != BondKind::Spring || b.broken[i]) continue;
    const Eigen::Vector3d d = e.position.Get(b.second[i]) - e.position.Get(b.first[i]);
    const double length = d.norm();
    const double stretch = length - b.restLength[i];
    const double force = b.axial[i] * stretch;
    b.axialForce[i] = force;
    b.force1.Set(i, (force / length) * d);
    if (energy) sum.spring += 0.5 * b.axial[i] * stretch * stretch;
  }
}

void EvaluateBonds(DiscreteDomain& domain, const BondUpdate::Options& options) {
  BondArrays& b = domain.Bonds();
  const long n = static_cast<long>(b.Size());
  static thread_local std::vector<std::uint8_t> flags; // grows once: no allocation per step
  flags.resize(b.Size());
  const BeamKernelData data(domain.Elements(), b, flags);
  // Scratch of the calling thread (one slot per OpenMP thread + one for the serial passes),
  // reached from the parallel region through this reference, never through the thread_local.
  static thread_local std::vector<EnergySum> scratch;
  scratch.assign(ThreadCount() + 1, EnergySum{});
  std::vector<EnergySum>& sums = scratch;
  auto kernel = [&](long begin, long end, EnergySum& sum) {
    if (options.computeEnergy)
      BeamKernel<true>(data, begin, end, sum);
    else
      BeamKernel<false>(data, begin, end, sum);
  };
  // A plain branch rather than an OpenMP `if` clause, which still costs a futex call per step.
  if (n < ParallelThreshold) {
    kernel(0, n, sums[0]);
  } else {
#pragma omp parallel
    {
      int threads = 1;
#ifdef _OPENMP
      threads = omp_get_num_threads();
#endif
      const int id = ThreadId();
      const long chunk = (n + threads - 1) / threads;
      const long begin = std::min(n, id * chunk), end = std::min(n, begin + chunk);
      kernel(begin, end, sums[id]);
    }
  }
  EnergySum& extra = sums.back();
  for (std::uint32_t i = 0; i < b.Size(); ++i)
    if (flags[i]) ExactBeam(domain, i, options.computeEnergy, extra);
  SpringBonds(domain, options.computeEnergy, extra);
  if (options.computeEnergy) {
    EnergyAccount& acc = domain.energy;
    acc.tension = acc.bending = acc.torsion = acc.spring = 0.;
    for (const EnergySum& s : sums) { // fixed order: deterministic for a fixed thread count
      acc.spring += s.spring;
      acc.tension += s.tension;
      acc.bending += s.bending;
      acc.torsion += s.torsion;
    }
  }
}

void BreakOverstressedBeams(DiscreteDomain& domain) {
  BondArrays& b = domain.Bonds();
  for (std::uint32_t i = 0; i < b.Size(); ++i)
    if (!b.broken[i] && b.kind[i] == BondKind::Beam && b.stressRatio[i] >= 1.) domain.Break(i);
}

// Adds to element i the responses of its intact incident bonds.
inline void GatherOne(const DiscreteDomain::Adjacency& adj, const BondArrays& b, ElementArrays& e,
                      long i) {
  double fx = 0., fy = 0., fz = 0., tx = 0., ty = 0., tz = 0.;
  for (std::uint32_t k = adj.start[i]; k < adj.start[i + 1]; ++k) {
    const std::uint32_t j = adj.bond[k];
    if (b.broken[j]) continue;
    if (b.first[j] == static_cast<std::uint32_t>(i)) {
      fx += b.force1.x[j], fy += b.force1.y[j], fz += b.force1.z[j];
      tx += b.torque1.x[j], ty += b.torque1.y[j], tz += b.torque1.z[j];
    } else {
      fx -= b.force1.x[j], fy -= b.force1.y[j], fz -= b.force1.z[j];
      tx += b.torque2.x[j], ty += b.torque2.y[j], tz += b.torque2.z[j];
    }
  }
  e.force.x[i] += fx, e.force.y[i] += fy, e.force.z[i] += fz;
  e.torque.x[i] += tx, e.torque.y[i] += ty, e.torque.z[i] += tz;
}

void GatherOnElements(DiscreteDomain& domain) {
  const DiscreteDomain::Adjacency& adj = domain.GetAdjacency();
  ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const long n = static_cast<long>(e.Size());
  if (n < ParallelThreshold) {
    for (long i = 0; i < n; ++i) GatherOne(adj, b, e, i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) GatherOne(adj, b, e, i);
}

} // namespace

BeamStiffness BondUpdate::StiffnessOf(const BondArrays& b, std::size_t i) {
  BeamStiffness k;
  k.axial = b.axial[i];
  k.bending = b.bending[i];
  k.shear = b.shear[i];
  k.torsion = b.torsion[i];
  k.radius = b.beamRadius[i];
  k.area = M_PI * k.radius * k.radius;
  k.inertia = 0.25 * k.area * k.radius * k.radius;
  k.polar = 2. * k.inertia;
  k.failureStress = b.failureStress[i];
  return k;
}

BeamRest BondUpdate::RestOf(const BondArrays& b, std::size_t i) {
  return {b.axis1.Get(i), b.axis2.Get(i), b.reference1.Get(i), b.reference2.Get(i),
          b.restLength[i]};
}

void BondUpdate::Apply(DiscreteDomain& domain, const Options& options) {
  EvaluateBonds(domain, options);
  if (options.allowFailure) BreakOverstressedBeams(domain);
  GatherOnElements(domain);
}

} // namespace DEM
