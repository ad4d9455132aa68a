#include "GranOO/DEM/CouetteDrag.hpp"

#include "GranOO/Util/Error.hpp"

#include <algorithm>
#include <cmath>

namespace DEM {

void CouetteDrag::Apply(DiscreteDomain& domain, const std::vector<std::uint32_t>& elements,
                        std::uint32_t tool, double film, const CouetteDragOptions& options) {
  ElementArrays& e = domain.Elements();
  if (tool >= e.Size() || !e.IsPlane(tool))
    throw Util::Error("the Couette flow needs a plane element as its tool");
  if (!(film > 0.) || !std::isfinite(film))
    throw Util::Error("the fluid film thickness must be positive, not " + std::to_string(film));
  const Eigen::Vector3d n = e.PlaneNormal(tool), toolVelocity = e.velocity.Get(tool);
  const Eigen::Vector3d sliding = toolVelocity - toolVelocity.dot(n) * n;
  const double speed = sliding.norm();
  if (!(speed > 0.)) return; // a still tool drives no flow
  const Eigen::Vector3d t = sliding / speed, b = t.cross(n);
  const double eta = options.viscosity, h = domain.timeStep;
  const double spin = options.vorticityFactor * speed / film; // eq 4.12
  const Eigen::Vector3d origin = e.position.Get(tool);
  for (const std::uint32_t i : elements) {
    if (e.IsPlane(i)) continue;
    const double r = e.radius[i];
    const double height = (e.position.Get(i) - origin).dot(n);
    const double flow = speed * std::clamp(1. - height / film, 0., 1.); // eq 4.11
    const double v = (e.velocity.Get(i) + h * e.acceleration.Get(i)).dot(t);
    const double w = (e.angularVelocity.Get(i) + h * e.angularAcceleration.Get(i)).dot(b);
    const double inside = height < film ? 1. : 0.; // no fluid turns above the film
    e.force.Add(i, options.forceCoefficient * M_PI * eta * r * (flow - v) * t); // eq 4.9
    e.torque.Add(i, options.torqueCoefficient * M_PI * eta * r * r * r *
                        (inside * spin - w) * b); // eq 4.10
  }
}

} // namespace DEM
