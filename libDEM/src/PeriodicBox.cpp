#include "GranOO/DEM/PeriodicBox.hpp"

#include "GranOO/Util/StringConversion.hpp"

namespace DEM {

std::string PeriodicBox::Axes() const {
  std::string axes;
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) axes += AxisName(a);
  return axes;
}

std::optional<std::array<bool, 3>> PeriodicBox::ParseAxes(const std::string& axes) {
  std::array<bool, 3> periodic = {false, false, false};
  for (const char c : axes) {
    const int a = AxisOf(c);
    if (a < 0 || periodic[a]) return std::nullopt;
    periodic[a] = true;
  }
  return periodic;
}

std::string PeriodicBox::Defect() const {
  for (int a = 0; a < 3; ++a) {
    const std::string axis = AxisName(a);
    if (!std::isfinite(lower[a]))
      return "the lower corner along " + axis + " must be finite";
    if (periodic[a] && !(length[a] > 0. && std::isfinite(length[a])))
      return "the period along " + axis + " must be positive and finite, not " +
             Util::StringConversion::ToText(length[a]);
  }
  return {};
}

} // namespace DEM
