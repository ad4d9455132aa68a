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

BeamStiffness StiffnessOf(const BondArrays& b, std::size_t i) {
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
void BeamKernel(const BeamKernelData& k, long begin, long end, bool energy, EnergySum& sum) {
  double eTension = 0., eBending = 0., eTorsion = 0.;
#pragma omp simd reduction(+ : eTension, eBending, eTorsion)
  for (long i = begin; i < end; ++i) {
    const double live = (k.kind[i] == BondKind::Beam && !k.broken[i]) ? 1. : 0.;
    const std::uint32_t i1 = k.first[i], i2 = k.second[i];
    const double dx = k.px[i2] - k.px[i1], dy = k.py[i2] - k.py[i1], dz = k.pz[i2] - k.pz[i1];
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double invLength = 1. / length;
    const double ux = dx * invLength, uy = dy * invLength, uz = dz * invLength;
    const double w1 = k.qw[i1], x1 = k.qx[i1], y1 = k.qy[i1], z1 = k.qz[i1];
    const double w2 = k.qw[i2], x2 = k.qx[i2], y2 = k.qy[i2], z2 = k.qz[i2];
    double a1x, a1y, a1z, a2x, a2y, a2z, e1x, e1y, e1z, e2x, e2y, e2z;
    GRANOO_ROTATE(w1, x1, y1, z1, k.a1x[i], k.a1y[i], k.a1z[i], a1x, a1y, a1z);
    GRANOO_ROTATE(w2, x2, y2, z2, -k.a2x[i], -k.a2y[i], -k.a2z[i], a2x, a2y, a2z);
    GRANOO_ROTATE(w1, x1, y1, z1, k.r1x[i], k.r1y[i], k.r1z[i], e1x, e1y, e1z);
    GRANOO_ROTATE(w2, x2, y2, z2, k.r2x[i], k.r2y[i], k.r2z[i], e2x, e2y, e2z);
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
    const double f1x_ = e1x - h1 * (a1x + ux), f1y_ = e1y - h1 * (a1y + uy),
                 f1z_ = e1z - h1 * (a1z + uz);
    const double f2x_ = e2x - h2 * (a2x + ux), f2y_ = e2y - h2 * (a2y + uy),
                 f2z_ = e2z - h2 * (a2z + uz);
    const double sinTwist = ux * (f1y_ * f2z_ - f1z_ * f2y_) + uy * (f1z_ * f2x_ - f1x_ * f2z_) +
                            uz * (f1x_ * f2y_ - f1y_ * f2x_);
    const double cosTwist = f1x_ * f2x_ + f1y_ * f2y_ + f1z_ * f2z_;
    const double twist = sinTwist * AngleOverSineSeries(sinTwist * sinTwist);
    const bool outOfSeries = s1 >= SeriesLimit * SeriesLimit || s2 >= SeriesLimit * SeriesLimit ||
                             cos1 <= 0. || cos2 <= 0. ||
                             sinTwist * sinTwist >= SeriesLimit * SeriesLimit || cosTwist <= 0.;
    k.needsExact[i] = (outOfSeries && live > 0.) ? 1 : 0;
    // Reactions, SPEC eq C.31 (see BeamLaw::Evaluate).
    const double elongation = length - k.restLength[i];
    const double normal = live * k.axial[i] * elongation;
    const double kb = live * k.bending[i], kt = live * k.torsion[i];
    const double shear = 3. * kb * invLength;
    const double sx = th1x + th2x, sy = th1y + th2y, sz = th1z + th2z;
    k.f1x[i] = normal * ux + shear * (uy * sz - uz * sy);
    k.f1y[i] = normal * uy + shear * (uz * sx - ux * sz);
    k.f1z[i] = normal * uz + shear * (ux * sy - uy * sx);
    const double mt = kt * twist;
    k.t1x[i] = mt * ux - kb * (th2x + 2. * th1x);
    k.t1y[i] = mt * uy - kb * (th2y + 2. * th1y);
    k.t1z[i] = mt * uz - kb * (th2z + 2. * th1z);
    k.t2x[i] = -mt * ux - kb * (2. * th2x + th1x);
    k.t2y[i] = -mt * uy - kb * (2. * th2y + th1y);
    k.t2z[i] = -mt * uz - kb * (2. * th2z + th1z);
    k.axialForce[i] = normal;
    // Maximum principal stress at mid-span, SPEC eqs 3.21-3.23 (BeamLaw::PrincipalStress).
    const double r = k.beamRadius[i];
    const double area = M_PI * r * r, inertia = 0.25 * area * r * r;
    const double dtx = th2x - th1x, dty = th2y - th1y, dtz = th2z - th1z;
    const double midMoment = 0.5 * kb * std::sqrt(dtx * dtx + dty * dty + dtz * dtz);
    const double sigma = (midMoment * r / inertia + normal / area) * live;
    const double tau = std::abs(mt) * r / (2. * inertia) * live;
    const double principal = 0.5 * (sigma + std::sqrt(sigma * sigma + 4. * tau * tau));
    // A threshold <= 0 means unbreakable (ConvertBondToBeam's default).
    const double threshold = k.failureStress[i];
    k.stressRatio[i] = (live > 0. && threshold > 0.) ? principal / threshold : 0.;
    if (energy) {
      const double inSeries = outOfSeries ? 0. : 1.; // flagged bonds are added by ExactBeam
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
  const BeamRest rest{b.axis1.Get(i), b.axis2.Get(i), b.reference1.Get(i), b.reference2.Get(i),
                      b.restLength[i]};
  const BeamStiffness k = StiffnessOf(b, i);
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
#pragma omp parallel if (n >= ParallelThreshold)
  {
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_num_threads();
#endif
    const int id = ThreadId();
    const long chunk = (n + threads - 1) / threads;
    const long begin = std::min(n, id * chunk), end = std::min(n, begin + chunk);
    BeamKernel(data, begin, end, options.computeEnergy, sums[id]);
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

void GatherOnElements(DiscreteDomain& domain) {
  const DiscreteDomain::Adjacency& adj = domain.GetAdjacency();
  ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const long n = static_cast<long>(e.Size());
#pragma omp parallel for schedule(static) if (n >= ParallelThreshold)
  for (long i = 0; i < n; ++i) {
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
}

} // namespace

void BondUpdate::Apply(DiscreteDomain& domain, const Options& options) {
  EvaluateBonds(domain, options);
  if (options.allowFailure) BreakOverstressedBeams(domain);
  GatherOnElements(domain);
}

} // namespace DEM
