#pragma once

// A quasi-static tension test along X (SPEC §6.1) seen from the plugins: the <Load> that pulls
// a face, and E_M, nu_M of the current state (eqs 3.11-3.12). Shared by ComputeElasticProperties
// and the ElasticProperties sensor of WriteSensors.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/TensionElasticity.hpp"

#include <string>

namespace Plugins {

class TensionTest {
public:
  struct Faces {
    std::string min = "xMin", max = "xMax", radius = "radius";
  };
  // loadId empty: the first <Load>. Util::Error (before the run) when there is no such load or
  // the face sets do not give an equivalent cylinder.
  TensionTest(DEM::ComputeProblem& problem, const std::string& loadId, const Faces& faces);

  // F is the load's total force now, projected on the outward X direction of the face it pulls
  // (+X for a face beyond the middle of the sample, -X otherwise): tension is positive whichever
  // face carries the load. NaN moduli while dL = 0.
  DEM::TensionElasticity Measure(const DEM::ComputeProblem& problem, const DEM::DiscreteDomain& domain,
                                 double* force = nullptr) const;

private:
  const DEM::LoadInput* load_ = nullptr;
  Faces faces_;
  std::vector<std::uint32_t> loaded_;
};

} // namespace Plugins
