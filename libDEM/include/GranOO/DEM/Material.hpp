#pragma once

#include <string>

namespace DEM {

// An elastic material given to elements by name (SetMaterial): the contact laws that need
// moduli (Hertz, Continuous) read them from the materials of the two elements of a pair, and
// the element's density (hence mass and inertia) is the material's.
struct Material {
  std::string name;
  double youngModulus = 0.; // Pa, > 0
  double poissonRatio = 0.; // in (-1, 0.5]
  double density = 0.;      // kg/m^3, > 0

  bool operator==(const Material& o) const {
    return name == o.name && youngModulus == o.youngModulus && poissonRatio == o.poissonRatio &&
           density == o.density;
  }
  // Empty when the values are physical, else what is wrong.
  std::string Defect() const;
};

} // namespace DEM
