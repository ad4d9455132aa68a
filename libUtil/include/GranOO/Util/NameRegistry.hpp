#pragma once

#include "GranOO/Util/Error.hpp"

#include <map>
#include <optional>
#include <string>
#include <typeinfo>
#include <vector>

namespace Util {

// The name bookkeeping behind Factory<Base>, kept out of the template: canonical names and
// their aliases, duplicate detection and "unknown name" errors with suggestions.
class NameRegistry {
public:
  // kindName is how messages call an entry ("plugin"); see Factory::SetKindName.
  explicit NameRegistry(std::string kindName);

  // Adds name and its aliases. Throws Util::Error, adding nothing, when a name is empty or is
  // already taken by a name or an alias.
  void Add(const std::string& name, const std::vector<std::string>& aliases);
  // The canonical name for a name or alias; exact, case-sensitive match.
  std::optional<std::string> Canonical(const std::string& nameOrAlias) const;
  // Throws "unknown <kind> 'name'" with up to three closest names or aliases suggested.
  [[noreturn]] void ThrowUnknown(const std::string& name, const SourceLocation& where) const;

  std::vector<std::string> NamesAndAliases() const;
  const std::string& KindName() const { return kindName_; }
  void SetKindName(std::string kindName) { kindName_ = std::move(kindName); }

  // The readable (demangled) name of a type, "DEM::PlugIn".
  static std::string TypeName(const std::type_info& type);

private:
  void CheckFree(const std::string& name) const;
  std::string kindName_;
  std::map<std::string, std::string> canonical_; // name or alias -> name
};

} // namespace Util
