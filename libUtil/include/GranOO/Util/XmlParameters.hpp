#pragma once

#include "GranOO/Util/Error.hpp"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace Util {

// The ${name} parameters of an input file. A value comes from the command line override
// (-D name=value) if one is given, else from the file's <Parameter Name="name" Value="..."/>
// default. Values are literal text: a value is not itself scanned for ${...}.
class XmlParameters {
public:
  XmlParameters() = default;
  // Throws Util::Error for an override whose name is not a valid parameter name.
  explicit XmlParameters(std::map<std::string, std::string> overrides);

  // A default declared in the file; declaring the same name twice is an error.
  void Declare(const std::string& name, const std::string& value, const SourceLocation& where);
  // Records that the file refers to ${name} somewhere (for UnusedOverrides).
  void NoteReference(const std::string& name);

  // text with every ${name} replaced by its value. An undefined name, an unterminated "${" or
  // an empty "${}" throws Util::Error at where, listing the known parameters.
  std::string Substitute(const std::string& text, const SourceLocation& where) const;

  // The names referred to as ${name} in text, in order, malformed references skipped.
  static std::vector<std::string> References(const std::string& text);
  // A name starts with a letter or '_' and goes on with letters, digits, '_', '.' or '-'.
  static bool IsValidName(const std::string& name);

  // Overrides naming a parameter that is neither declared in the file nor referred to.
  std::vector<std::string> UnusedOverrides() const;
  // The value each known parameter takes (overrides applied), sorted by name.
  std::map<std::string, std::string> Values() const;
  std::vector<std::string> KnownNames() const;

private:
  const std::string* Find(const std::string& name) const;
  std::map<std::string, std::string> overrides_;
  std::map<std::string, std::string> defaults_;
  std::map<std::string, int> declarationLines_;
  std::set<std::string> referenced_;
};

} // namespace Util
