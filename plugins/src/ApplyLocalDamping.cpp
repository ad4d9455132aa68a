// ApplyLocalDamping (ApplyLocalDamping3D): Cundall's non-viscous local damping for quasi-static
// runs, our documented replacement for the thesis's unspecified Tchamwa-Wielgosz scheme
// (thesis §3.4.1, GAP-17). Per component of every element:
//
//   f_i <- f_i - alpha |f_i| sign(v_i),        tau_i <- tau_i - alpha |tau_i| sign(omega_i)
//
// The damping force opposes the motion and is proportional to the out-of-balance force, so it
// vanishes with it: the run converges to the static solution whatever alpha, with no viscosity
// to tune to a frequency, and rigid-body motion at constant velocity is not damped.
//
// Placement: after every force computation (ApplyLoad, ApplyBondLoad) and before the
// Integrate plugins. The velocity used is the one in the arrays at that point, v_{n-1} (the
// velocity Verlet update to v_n needs the very forces being damped); for a slowly varying
// motion its sign is that of v_n.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Coefficient", "double", "0.7", "",
     "damping coefficient alpha in [0, 1): the fraction of the out-of-balance force removed"},
};

// f <- f - alpha |f| sign(v) for one component.
inline double Damped(double f, double v, double alpha) {
  const double sign = (v > 0.) - (v < 0.);
  return f - alpha * std::abs(f) * sign;
}

class ApplyLocalDamping final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    alpha_ = ReadDouble(element, attributeSpecs, "Coefficient");
    Require(alpha_ >= 0. && alpha_ < 1., element, "Coefficient",
            "the damping coefficient must lie in [0, 1), not " + Text(alpha_),
            "1 would remove the whole force; 0.7 (Cundall's usual value) is the default");
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::ElementArrays& e = problem.Domain().Elements();
    const long n = static_cast<long>(e.Size());
    double* const f[6] = {e.force.x.data(),  e.force.y.data(),  e.force.z.data(),
                          e.torque.x.data(), e.torque.y.data(), e.torque.z.data()};
    const double* const v[6] = {e.velocity.x.data(),        e.velocity.y.data(),
                                e.velocity.z.data(),        e.angularVelocity.x.data(),
                                e.angularVelocity.y.data(), e.angularVelocity.z.data()};
    const double alpha = alpha_;
    // One parallel region (none for small domains, where it costs more than the work), one
    // vectorisable loop per component.
#pragma omp parallel if (n >= 4096)
    for (int c = 0; c < 6; ++c) {
      double* const force = f[c];
      const double* const velocity = v[c];
#pragma omp for simd schedule(static) nowait
      for (long i = 0; i < n; ++i) force[i] = Damped(force[i], velocity[i], alpha);
    }
  }

private:
  double alpha_ = 0.;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyLocalDamping, "ApplyLocalDamping", ({"ApplyLocalDamping3D"}),
                       "Cundall local damping f -= alpha |f| sign(v) for quasi-static runs; "
                       "place it after the force plugins, before the integrators",
                       (attributeSpecs))

} // namespace Plugins
