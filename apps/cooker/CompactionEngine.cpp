#include "CompactionEngine.hpp"
#include "CompactionOutcome.hpp"

#include "GranOO/DEM/ParallelSum.hpp"
#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

CompactionEngine::CompactionEngine(Packing& packing, Container& container,
                                   const Parameters& parameters)
    : p_(packing), c_(container), par_(parameters) {
  const std::size_t n = p_.Size();
  if (n == 0) throw Util::Error("a compaction needs elements");
  wallDamping_.resize(n);
  sqrtMass_.resize(n);
  double massMin = p_.mass[0];
  for (std::size_t i = 0; i < n; ++i) {
    massMin = std::min(massMin, p_.mass[i]);
    baseRadiusMax_ = std::max(baseRadiusMax_, p_.baseRadius[i]);
    wallDamping_[i] = 2. * par_.dampingRatio * std::sqrt(par_.stiffness * p_.mass[i]);
    sqrtMass_[i] = std::sqrt(p_.mass[i]);
  }
  dt_ = dt0_ = par_.timeStepFactor * std::sqrt(massMin / par_.stiffness);
  partial_.resize((n + Chunk - 1) / Chunk);
  SetRadiusScale(1.);
}

void CompactionEngine::SetRadiusScale(double scale) {
  scale_ = scale;
  const std::size_t n = p_.Size();
  for (std::size_t i = 0; i < n; ++i) p_.radius[i] = scale * p_.baseRadius[i];
}

namespace {
// FIRE constants (Bitzek et al. 2006): step growth 1.1 after 5 positive steps, halving on a
// negative one, mixing 0.1 decaying by 0.99; the step stays within [0.1, 2] x the MD step.
constexpr double FireGrow = 1.1, FireShrink = 0.5, FireAlpha = 0.1, FireAlphaDecay = 0.99;
constexpr long FireDelay = 5;
constexpr double FireMaxStep = 2., FireMinStep = 0.1;
} // namespace

void CompactionEngine::SetMinimiser(bool on) {
  fire_ = on;
  dt_ = dt0_;
  alpha_ = FireAlpha;
  positive_ = 0;
}

double CompactionEngine::ForceResidual() const {
  const double mean = par_.stiffness * MeanOverlap();
  if (!(mean > 0.)) return 0.;
  return std::sqrt(last_.force2 / static_cast<double>(p_.Size())) / mean;
}

double CompactionEngine::WallPressure() const {
  const double area = c_.WallArea();
  return area > 0. ? (last_.forceLo + last_.forceHi + last_.forceLateral) / area : 0.;
}

double CompactionEngine::VirialPressure() const { return last_.virial / (3. * c_.Volume()); }

// Along a periodic axis, brings every element back into the box (between two builds the
// list's displacements are then continuous).
void CompactionEngine::Wrap() {
  const double lower[3] = {c_.xLo, c_.yLo, c_.zLo};
  std::vector<double>* axis[3] = {&p_.x, &p_.y, &p_.z};
  for (int a = 0; a < 3; ++a) {
    if (!c_.periodic[a]) continue;
    const double period = c_.Period(a);
    for (double& v : *axis[a]) v -= period * std::floor((v - lower[a]) / period);
  }
}

void CompactionEngine::Rebuild() {
  const auto start = std::chrono::steady_clock::now();
  Wrap();
  list_.Build(p_.x, p_.y, p_.z, p_.radius, par_.skin,
              {c_.Period(0), c_.Period(1), c_.Period(2)}, {c_.xLo, c_.yLo, c_.zLo});
  buildScale_ = scale_;
  rebuild_ = false;
  detectionSeconds_ += Seconds(start);
}

void CompactionEngine::Step() {
  // The list holds every pair that can touch while 2 max displacement + 2 radius growth < skin.
  const double growth = std::max(0., scale_ - buildScale_) * baseRadiusMax_;
  if (rebuild_ || 2. * growth >= par_.skin) Rebuild();
  const auto start = std::chrono::steady_clock::now();
  ComputeForces();
  Integrate();
  forceSeconds_ += Seconds(start);
  time_ += dt_; // the step Integrate used (FIRE adapts it before the kick)
  ++steps_;
}

bool CompactionEngine::Minimise(double tolerance, long maxSteps) {
  SetMinimiser(true);
  bool converged = false;
  for (long s = 0; s < maxSteps && !converged; ++s) {
    Step();
    if (s % 10 != 9) continue;
    const double load = c_.pressure * c_.EndArea();
    const bool wall = !c_.pressureWallFree || std::abs(last_.forceHi - load) < tolerance * load;
    converged = wall && ForceResidual() < tolerance;
  }
  SetMinimiser(false);
  for (double* v : {p_.vx.data(), p_.vy.data(), p_.vz.data()}) std::fill(v, v + p_.Size(), 0.);
  c_.wallVelocity = 0.;
  return converged;
}

void CompactionEngine::Settle(double gamma, double kineticRatio, double checkInterval,
                              double maxTime) {
  SetDrag(gamma);
  const long check = std::max(1L, static_cast<long>(checkInterval / dt_));
  for (long s = 1; s <= static_cast<long>(maxTime / dt_); ++s) {
    Step();
    if (s % check == 0 && KineticRatio() < kineticRatio) break;
  }
}

void CompactionEngine::ComputeForces() {
  const long n = static_cast<long>(p_.Size());
  const long chunks = static_cast<long>(partial_.size());
  // FIRE minimises the elastic energy: the viscous forces are left out (they only oppose the
  // velocity and would turn the power F.v negative).
  const double viscous = fire_ ? 0. : 1.;
  const double k = par_.stiffness, zeta2 = 2. * par_.dampingRatio * viscous, mu = par_.wallFriction;
  const double* x = p_.x.data();
  const double* y = p_.y.data();
  const double* z = p_.z.data();
  const double* vx = p_.vx.data();
  const double* vy = p_.vy.data();
  const double* vz = p_.vz.data();
  const double* r = p_.radius.data();
  const double* sm = sqrtMass_.data();
  const double* cw = wallDamping_.data();
  const double dampingFactor = zeta2 * std::sqrt(k) / (2. * std::sqrt(2.));
  double* fxOut = p_.fx.data();
  double* fyOut = p_.fy.data();
  double* fzOut = p_.fz.data();
  const Container c = c_;
  const bool cylinder = c.kind == Container::Kind::Cylinder;
  // The nearest image along the periodic axes (0: aperiodic, the reduction does nothing).
  const double period[3] = {c.Period(0), c.Period(1), c.Period(2)};
  const double inverse[3] = {period[0] > 0. ? 1. / period[0] : 0.,
                             period[1] > 0. ? 1. / period[1] : 0.,
                             period[2] > 0. ? 1. / period[2] : 0.};

#pragma omp parallel for schedule(static) if (n >= DEM::ParallelThreshold)
  for (long chunk = 0; chunk < chunks; ++chunk) {
    Partial s{};
    const long end = std::min(n, (chunk + 1) * Chunk);
    for (long i = chunk * Chunk; i < end; ++i) {
      const double xi = x[i], yi = y[i], zi = z[i], ri = r[i];
      double fx = 0., fy = 0., fz = 0.;
      // element-element contacts (each pair seen from both sides: halves for the sums). The
      // loop is branch-free (a pair out of contact contributes zeros): half the listed pairs
      // touch, and a branch on it is mispredicted every other time (an explicit SIMD loop over
      // these ~12-long rows was slower still).
      const std::uint32_t* row = list_.Row(i);
      const std::uint32_t count = list_.Count(i);
      const double si = sm[i];
      double potential = 0., virial = 0., contacts = 0., overlapSum = 0., maxOverlap = 0.;
      for (std::uint32_t a = 0; a < count; ++a) {
        const std::uint32_t j = row[a];
        double dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
        dx -= period[0] * std::nearbyint(dx * inverse[0]);
        dy -= period[1] * std::nearbyint(dy * inverse[1]);
        dz -= period[2] * std::nearbyint(dz * inverse[2]);
        const double sum = ri + r[j];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double touching = d2 < sum * sum ? 1. : 0.;
        const double d = std::sqrt(d2);
        const double delta = touching * (sum - d);
        const double inv = 1. / std::max(d, 1e-12);
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double vn = (vx[j] - vx[i]) * nx + (vy[j] - vy[i]) * ny + (vz[j] - vz[i]) * nz;
        // c = 2 zeta sqrt(k m*), sqrt(m*) = sqrt(m1 m2 / (m1 + m2)) taken as
        // (sqrt m1 + sqrt m2) / (2 sqrt 2) (exact for equal masses, +5% at the extreme radii of
        // chi = 0.25)
        const double damping = dampingFactor * (si + sm[j]);
        const double f = touching * std::max(0., k * delta - damping * vn);
        fx -= f * nx, fy -= f * ny, fz -= f * nz;
        potential += 0.25 * k * delta * delta;
        virial += 0.5 * f * d;
        contacts += 0.5 * touching;
        overlapSum += 0.5 * delta;
        maxOverlap = std::max(maxOverlap, delta);
      }
      s.potential += potential, s.virial += virial, s.contacts += contacts;
      s.overlapSum += overlapSum, s.maxOverlap = std::max(s.maxOverlap, maxOverlap);
      // shear wall x = xLo (normal +x)
      if (!c.periodic[0]) {
        const double delta = ri - (xi - c.xLo);
        if (delta > 0.) {
          const double f = std::max(0., k * delta - viscous * cw[i] * vx[i]);
          fx += f;
          s.forceLo += f;
          s.potential += 0.5 * k * delta * delta;
          if (c.shearFriction && f > 0.) {
            const double ty = vy[i] - c.shearVelocity, tz = vz[i];
            const double vt = std::sqrt(ty * ty + tz * tz);
            if (vt > 0.) {
              const double ft = std::min(mu * f, cw[i] * vt) / vt;
              fy -= ft * ty, fz -= ft * tz;
            }
          }
        }
      }
      // pressure wall x = xHi (normal -x)
      if (!c.periodic[0]) {
        const double delta = ri - (c.xHi - xi);
        if (delta > 0.) {
          const double f = std::max(0., k * delta + viscous * cw[i] * (vx[i] - c.wallVelocity));
          fx -= f;
          s.forceHi += f;
          s.potential += 0.5 * k * delta * delta;
        }
      }
      // lateral walls
      if (cylinder) {
        const double rho2 = yi * yi + zi * zi;
        const double limit = c.radius - ri;
        if (limit <= 0. || rho2 > limit * limit) {
          const double rho = std::sqrt(rho2);
          const double delta = rho + ri - c.radius;
          if (rho > 0. && delta > 0.) {
            const double ny = yi / rho, nz = zi / rho;
            const double f = std::max(0., k * delta + viscous * cw[i] * (vy[i] * ny + vz[i] * nz));
            fy -= f * ny, fz -= f * nz;
            s.forceLateral += f;
            s.potential += 0.5 * k * delta * delta;
          }
        }
      } else {
        auto plane = [&](double delta, double outward, double& force) {
          // outward: the element's velocity component towards the wall
          if (delta <= 0.) return;
          const double f = std::max(0., k * delta + viscous * cw[i] * outward);
          force += f;
          s.forceLateral += f;
          s.potential += 0.5 * k * delta * delta;
        };
        double fyLo = 0., fyHi = 0., fzLo = 0., fzHi = 0.;
        if (!c.periodic[1]) {
          plane(ri - (yi - c.yLo), -vy[i], fyLo);
          plane(ri - (c.yHi - yi), vy[i], fyHi);
        }
        if (!c.periodic[2]) {
          plane(ri - (zi - c.zLo), -vz[i], fzLo);
          plane(ri - (c.zHi - zi), vz[i], fzHi);
        }
        fy += fyLo - fyHi;
        fz += fzLo - fzHi;
      }
      fxOut[i] = fx, fyOut[i] = fy, fzOut[i] = fz;
      s.power += fx * vx[i] + fy * vy[i] + fz * vz[i];
      s.velocity2 += vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
      s.force2 += fx * fx + fy * fy + fz * fz;
    }
    partial_[chunk] = s;
  }
}

void CompactionEngine::Integrate() {
  const long n = static_cast<long>(p_.Size());
  const long chunks = static_cast<long>(partial_.size());

  // Sums of the force pass, in chunk order.
  Measures sum;
  for (const Partial& s : partial_) {
    sum.potential += s.potential;
    sum.virial += s.virial;
    sum.contacts += s.contacts;
    sum.forceLo += s.forceLo;
    sum.forceHi += s.forceHi;
    sum.forceLateral += s.forceLateral;
    sum.overlapSum += s.overlapSum;
    sum.maxOverlap = std::max(sum.maxOverlap, s.maxOverlap);
    sum.power += s.power;
    sum.velocity2 += s.velocity2;
    sum.force2 += s.force2;
  }
  const double wallForce = c_.pressureWallFree ? sum.forceHi - c_.pressure * c_.EndArea() : 0.;

  // FIRE: adapt the step and the mixing from the power, before the kick.
  double mix = 0., keep = 1.;
  bool stop = false;
  if (fire_) {
    const double power = sum.power + wallForce * c_.wallVelocity;
    if (power > 0.) {
      if (++positive_ > FireDelay) {
        dt_ = std::min(dt_ * FireGrow, FireMaxStep * dt0_);
        alpha_ *= FireAlphaDecay;
      }
    } else {
      positive_ = 0;
      dt_ = std::max(dt_ * FireShrink, FireMinStep * dt0_);
      alpha_ = FireAlpha;
      stop = true;
    }
    const double v2 = sum.velocity2 + c_.wallVelocity * c_.wallVelocity;
    const double f2 = sum.force2 + wallForce * wallForce;
    if (!stop && f2 > 0.) {
      keep = 1. - alpha_;
      mix = alpha_ * std::sqrt(v2 / f2);
    }
  }
  const double dt = dt_, gamma = fire_ ? 0. : drag_;
  double* x = p_.x.data();
  double* y = p_.y.data();
  double* z = p_.z.data();
  double* vx = p_.vx.data();
  double* vy = p_.vy.data();
  double* vz = p_.vz.data();
  const double* fx = p_.fx.data();
  const double* fy = p_.fy.data();
  const double* fz = p_.fz.data();
  const double* im = p_.inverseMass.data();
  const double* m = p_.mass.data();
  const double* bx = list_.BuildX().data();
  const double* by = list_.BuildY().data();
  const double* bz = list_.BuildZ().data();

#pragma omp parallel for schedule(static) if (n >= DEM::ParallelThreshold)
  for (long chunk = 0; chunk < chunks; ++chunk) {
    double kinetic = 0., displacement2 = 0.;
    const long end = std::min(n, (chunk + 1) * Chunk);
    for (long i = chunk * Chunk; i < end; ++i) {
      double ux = vx[i], uy = vy[i], uz = vz[i];
      if (stop) {
        // FIRE 2.0 restart: step back half a step and stop
        x[i] -= 0.5 * dt * ux, y[i] -= 0.5 * dt * uy, z[i] -= 0.5 * dt * uz;
        ux = uy = uz = 0.;
      }
      // leapfrog: v_{n+1/2} = v_{n-1/2} + dt (f_n / m - gamma v_{n-1/2}); x_{n+1} = x_n + dt v_{n+1/2}
      ux += dt * (fx[i] * im[i] - gamma * ux);
      uy += dt * (fy[i] * im[i] - gamma * uy);
      uz += dt * (fz[i] * im[i] - gamma * uz);
      if (mix > 0.) { // FIRE mixing towards the force
        ux = keep * ux + mix * fx[i];
        uy = keep * uy + mix * fy[i];
        uz = keep * uz + mix * fz[i];
      }
      vx[i] = ux, vy[i] = uy, vz[i] = uz;
      x[i] += dt * ux, y[i] += dt * uy, z[i] += dt * uz;
      kinetic += 0.5 * m[i] * (ux * ux + uy * uy + uz * uz);
      const double dx = x[i] - bx[i], dy = y[i] - by[i], dz = z[i] - bz[i];
      displacement2 = std::max(displacement2, dx * dx + dy * dy + dz * dz);
    }
    partial_[chunk].kinetic = kinetic;
    partial_[chunk].displacement2 = displacement2;
  }
  double displacement2 = 0.;
  for (const Partial& s : partial_) {
    sum.kinetic += s.kinetic;
    displacement2 = std::max(displacement2, s.displacement2);
  }

  // The pressure wall: pushed by the elements, held by the pressure.
  if (c_.pressureWallFree) {
    double u = c_.wallVelocity;
    if (stop) c_.xHi -= 0.5 * dt * u, u = 0.;
    u += dt * (wallForce / c_.wallMass - gamma * u);
    if (mix > 0.) u = keep * u + mix * wallForce;
    c_.wallVelocity = u;
    c_.xHi += dt * u;
    sum.kinetic += 0.5 * c_.wallMass * u * u;
  } else {
    c_.wallVelocity = 0.;
  }
  last_ = sum;
  const double growth = std::max(0., scale_ - buildScale_) * baseRadiusMax_;
  if (2. * std::sqrt(displacement2) + 2. * growth >= par_.skin) rebuild_ = true;
}

void CompactionOutcome::RecordEnd(const CompactionEngine& e, const Container& target, double scale,
                                  bool converged) {
  container = target;
  steps = e.Steps();
  timeStep = e.TimeStep();
  radiusScale = scale;
  stable = converged;
  kineticRatio = e.KineticRatio();
  meanOverlap = e.MeanOverlap();
  wallPressure = e.WallPressure();
  neighbourBuilds = e.Neighbours().Builds();
  detectionSeconds = e.DetectionSeconds();
  forceSeconds = e.ForceSeconds();
}
