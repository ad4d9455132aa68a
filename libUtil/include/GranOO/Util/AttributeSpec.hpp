#pragma once

#include <optional>
#include <string>
#include <vector>

namespace Util {

// The declaration of one XML attribute of a plugin (or any factory entry): what the input may
// write, its type, default, SI unit and a one-line description. Used to check inputs
// (XmlElement::CheckAttributes) and to generate the plugin documentation.
struct AttributeSpec {
  std::string name;                        // "YoungModulus"
  std::string type;                        // "double", "int", "long", "bool" or "string"
  std::optional<std::string> defaultValue; // as written in an input; std::nullopt = required
  std::string unit;                        // SI unit, "Pa"; empty for dimensionless or text
  std::string doc;                         // one line

  bool IsRequired() const { return !defaultValue.has_value(); }
  // The names of specs, in order (the argument of XmlElement::CheckAttributes).
  static std::vector<std::string> Names(const std::vector<AttributeSpec>& specs);
};

} // namespace Util
