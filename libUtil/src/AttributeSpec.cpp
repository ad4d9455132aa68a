#include "GranOO/Util/AttributeSpec.hpp"

namespace Util {

std::vector<std::string> AttributeSpec::Names(const std::vector<AttributeSpec>& specs) {
  std::vector<std::string> names;
  names.reserve(specs.size());
  for (const AttributeSpec& spec : specs)
    names.push_back(spec.name);
  return names;
}

} // namespace Util
