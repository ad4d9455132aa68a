#pragma once

#include <stdexcept>
#include <string>

namespace DEM {

// A bond or contact law's parameter out of its physical range: the plugin that read it reports
// it at the attribute's line of the input, with the hint.
struct LawParameterError : std::runtime_error {
  LawParameterError(std::string attributeName, const std::string& message, std::string hintText)
      : std::runtime_error(message), attribute(std::move(attributeName)),
        hint(std::move(hintText)) {}
  std::string attribute, hint;
};

} // namespace DEM
