#pragma once

#include "GranOO/DEM/TensionSpecimen.hpp"

#include <cstddef>

namespace DEM {

// The strains of the middle of a sample pulled along X, measured as a tensile test's
// extensometer and lateral gauge measure them, away from the ends whose supports disturb the
// strain field (Saint-Venant; docs/decisions.md, "Gauge section"). Displacements are the
// current positions minus the reference ones (ElementArrays::initialPosition); x0 is a
// reference abscissa and xc the middle of the equivalent specimen (DEM::TensionSpecimen) of
// the reference positions.
//
//  * axial strain: two slabs of elements, each of `slabThickness` mean element diameters,
//    centred on xc -/+ gaugeFraction L0 / 2; the change of the distance between their mean
//    abscissas over that distance;
//  * lateral strain: the elements within lateralFraction L0 / 2 of xc, in slices of
//    `slabThickness` diameters; in each slice the transverse displacements relative to the
//    slice's mean displacement, fitted by least squares to a uniform radial strain about the
//    slice's reference centroid: eps_r = sum(rho0 . du) / sum(|rho0|^2). A translation of a
//    slice does not enter eps_r; a rigid rotation, a twist or a bending of the sample enter
//    only through the chance correlation of x and rho0 within a slice (exactly none on a
//    sample symmetric about its axis), a relative error of order (slope) d / (R sqrt(n)).
//
// With the force F on the sample and its section S0 (cylinder: pi R0^2, eq 3.9):
// E = F / (S0 eps_a) and nu = -eps_r / eps_a, the extensometer's counterparts of eqs 3.11-3.12.
struct GaugeSection {
  struct Options {
    double gaugeFraction = 0.5;   // extensometer length / L0: slabs at -/+ L0 / 4 from xc
    double lateralFraction = 0.3; // length of the lateral gauge / L0
    double slabThickness = 2.;    // mean element diameters
  };
  double gaugeLength = 0.;   // distance between the two slabs' reference mean abscissas [m]
  double axialStrain = 0.;   // eps_a
  double lateralStrain = 0.; // eps_r
  std::size_t slabElements[2] = {0, 0}, lateralElements = 0;

  // Throws Util::Error when a slab or the lateral gauge holds fewer than 3 elements.
  static GaugeSection Measure(const DiscreteDomain& domain, const TensionSpecimen& initial,
                              const Options& options);
  static GaugeSection Measure(const DiscreteDomain& domain, const TensionSpecimen& initial) {
    return Measure(domain, initial, Options{});
  }

  // E_M and nu_M of the gauge section under the axial force `force` on the section `area`.
  double YoungModulus(double force, double area) const { return force / area / axialStrain; }
  double PoissonRatio() const { return -lateralStrain / axialStrain; }
};

} // namespace DEM
