#include "GranOO/Util/Contract.hpp"

#include <sstream>

namespace Util {

void FailContract(const char* kind, const char* condition, const char* file, int line,
                  const std::string& message) {
  std::ostringstream out;
  out << "contract violated (" << kind << " '" << condition << "' at " << file << ':' << line
      << "): " << message;
  throw ContractViolation(out.str());
}

} // namespace Util
