#include "GranOO/Util/Error.hpp"

#include <sstream>

namespace Util {

Error::Error(const std::string& message, SourceLocation where, std::string hint)
    : std::runtime_error(Format(message, where, hint)), message_(message),
      where_(std::move(where)), hint_(std::move(hint)) {}

std::string Error::Format(const std::string& message, const SourceLocation& where,
                          const std::string& hint) {
  std::ostringstream out;
  if (!where.file.empty()) {
    out << where.file;
    if (where.line > 0) out << ':' << where.line;
    out << ": ";
  }
  if (!where.element.empty()) out << '<' << where.element << "> ";
  if (!where.attribute.empty()) out << "attribute '" << where.attribute << "': ";
  out << message;
  if (!hint.empty()) out << "\n  hint: " << hint;
  return out.str();
}

} // namespace Util
