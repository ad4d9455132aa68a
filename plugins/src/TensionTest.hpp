#pragma once

// A quasi-static tension test along X (thesis §3.4.1) seen from the plugins: the <Load> that pulls
// a face (force control, the thesis's eq 3.10), or the <BoundaryCondition> that displaces it
// (displacement control, F its support reaction), and E_M, nu_M of the current state
// (eqs 3.11-3.12) on a cylinder (face sets xMin, xMax, radius) or a box (xMin ... zMax). Shared by ComputeElasticProperties
// and the ElasticProperties sensor of WriteSensors.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/GaugeSection.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"

#include <string>

namespace Plugins {

class TensionTest {
public:
  struct Faces {
    std::string min = "xMin", max = "xMax", radius = "radius";
  };
  // reactionId empty: F is a load's total force (loadId empty: the first <Load>); otherwise the
  // reaction of that <BoundaryCondition> (loadId must then be empty). Util::Error (before the
  // run) when there is no such load or condition, or the face sets do not give an equivalent
  // cylinder.
  TensionTest(DEM::ComputeProblem& problem, const std::string& loadId,
              const std::string& reactionId, const Faces& faces);

  // F is the load's total force now, or the support reaction on the condition's set (minus the
  // bond forces on it, SolveStatic's and ApplyBoundaryCondition's force arrays), projected on the outward X direction of the face it pulls
  // (+X for a face beyond the middle of the sample, -X otherwise): tension is positive whichever
  // face carries the load. NaN moduli while dL = 0.
  DEM::TensionElasticity Measure(const DEM::ComputeProblem& problem, const DEM::DiscreteDomain& domain,
                                 double* force = nullptr) const;
  // The equivalent specimen of the reference positions (cylinder or box, DEM::TensionSpecimen).
  DEM::TensionSpecimen Reference(const DEM::DiscreteDomain& domain) const;
  // The strains of the middle of the sample (DEM::GaugeSection) about that specimen.
  DEM::GaugeSection Gauge(const DEM::DiscreteDomain& domain,
                          const DEM::GaugeSection::Options& options) const;

private:
  const DEM::LoadInput* load_ = nullptr; // null: the reaction of a condition is measured
  const DEM::BoundaryConditionInput* condition_ = nullptr;
  Faces faces_;
  std::vector<std::uint32_t> loaded_;
};

} // namespace Plugins
