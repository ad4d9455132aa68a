#pragma once

#include <cstdint>
#include <string>

namespace DEM {

// Law carried by a bond. A Plain bond only records that two elements are tied (the cooker's
// output); ConvertBondToBeam turns it into a Beam, another plugin into a Spring.
enum class BondKind : std::uint8_t { Plain = 0, Beam = 1, Spring = 2 };

std::string ToString(BondKind kind);

} // namespace DEM
