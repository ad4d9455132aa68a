#include "GranOO/Util/XmlParameters.hpp"

#include "GranOO/Util/StringDistance.hpp"

#include <cctype>
#include <utility>

namespace Util {
namespace {

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

} // namespace

XmlParameters::XmlParameters(std::map<std::string, std::string> overrides)
    : overrides_(std::move(overrides)) {
  for (const auto& [name, value] : overrides_) {
    if (!IsValidName(name))
      throw Error("'" + name + "' is not a valid parameter name", {},
                  "write -D name=value with a name made of letters, digits, '_', '.' or '-'");
  }
}

bool XmlParameters::IsValidName(const std::string& name) {
  if (name.empty() || !IsNameStart(name[0])) return false;
  for (char c : name)
    if (!IsNameChar(c)) return false;
  return true;
}

void XmlParameters::Declare(const std::string& name, const std::string& value,
                            const SourceLocation& where) {
  if (!IsValidName(name))
    throw Error("'" + name + "' is not a valid parameter name", where,
                "use letters, digits, '_', '.' or '-', starting with a letter or '_'");
  const auto previous = declarationLines_.find(name);
  if (previous != declarationLines_.end())
    throw Error("parameter '" + name + "' is declared twice", where,
                "the first declaration is on line " + std::to_string(previous->second));
  defaults_[name] = value;
  declarationLines_[name] = where.line;
}

void XmlParameters::NoteReference(const std::string& name) { referenced_.insert(name); }

const std::string* XmlParameters::Find(const std::string& name) const {
  const auto overridden = overrides_.find(name);
  if (overridden != overrides_.end()) return &overridden->second;
  const auto declared = defaults_.find(name);
  return declared == defaults_.end() ? nullptr : &declared->second;
}

std::string XmlParameters::Substitute(const std::string& text, const SourceLocation& where) const {
  std::string result;
  std::size_t position = 0;
  while (true) {
    const std::size_t open = text.find("${", position);
    if (open == std::string::npos) break;
    const std::size_t close = text.find('}', open + 2);
    if (close == std::string::npos)
      throw Error("unterminated '${' in '" + text + "'", where, "write ${name}");
    const std::string name = text.substr(open + 2, close - open - 2);
    const std::string* value = Find(name);
    if (value == nullptr) {
      const std::vector<std::string> known = KnownNames();
      std::string hint = StringDistance::DidYouMean(StringDistance::ClosestNames(name, known));
      if (!hint.empty()) hint += ' ';
      hint += known.empty() ? std::string("no parameter is defined")
                            : "known parameters: " + StringDistance::QuotedList(known);
      hint += "; declare <Parameter Name=\"" + name +
              "\" Value=\"...\"/> under the root element or pass -D " + name + "=value";
      throw Error("undefined parameter '${" + name + "}'", where, hint);
    }
    result.append(text, position, open - position);
    result += *value;
    position = close + 1;
  }
  result.append(text, position, std::string::npos);
  return result;
}

std::vector<std::string> XmlParameters::References(const std::string& text) {
  std::vector<std::string> names;
  std::size_t open = text.find("${");
  while (open != std::string::npos) {
    const std::size_t close = text.find('}', open + 2);
    if (close == std::string::npos) break;
    names.push_back(text.substr(open + 2, close - open - 2));
    open = text.find("${", close + 1);
  }
  return names;
}

std::vector<std::string> XmlParameters::UnusedOverrides() const {
  std::vector<std::string> unused;
  for (const auto& entry : overrides_) {
    const std::string& name = entry.first;
    if (defaults_.count(name) == 0 && referenced_.count(name) == 0) unused.push_back(name);
  }
  return unused;
}

std::map<std::string, std::string> XmlParameters::Values() const {
  std::map<std::string, std::string> values = defaults_;
  for (const auto& [name, value] : overrides_)
    values[name] = value;
  return values;
}

std::vector<std::string> XmlParameters::KnownNames() const {
  std::vector<std::string> names;
  for (const auto& entry : Values())
    names.push_back(entry.first);
  return names;
}

} // namespace Util
