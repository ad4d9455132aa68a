#include "GranOO/Util/NameRegistry.hpp"

#include "GranOO/Util/StringDistance.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <set>
#include <utility>

namespace Util {

NameRegistry::NameRegistry(std::string kindName) : kindName_(std::move(kindName)) {}

void NameRegistry::CheckFree(const std::string& name) const {
  if (name.empty()) throw Error("cannot register a " + kindName_ + " with an empty name");
  const auto taken = canonical_.find(name);
  if (taken == canonical_.end()) return;
  const std::string owner =
      taken->second == name ? std::string("registered") : "an alias of '" + taken->second + "'";
  throw Error("duplicate " + kindName_ + " name '" + name + "'", {},
              "'" + name + "' is already " + owner + "; every name and alias must be unique");
}

void NameRegistry::Add(const std::string& name, const std::vector<std::string>& aliases) {
  CheckFree(name);
  std::set<std::string> fresh{name};
  for (const std::string& alias : aliases) {
    CheckFree(alias);
    if (!fresh.insert(alias).second)
      throw Error("alias '" + alias + "' is given twice for " + kindName_ + " '" + name + "'");
  }
  for (const std::string& each : fresh)
    canonical_[each] = name;
}

std::optional<std::string> NameRegistry::Canonical(const std::string& nameOrAlias) const {
  const auto found = canonical_.find(nameOrAlias);
  if (found == canonical_.end()) return std::nullopt;
  return found->second;
}

std::vector<std::string> NameRegistry::NamesAndAliases() const {
  std::vector<std::string> names;
  for (const auto& entry : canonical_)
    names.push_back(entry.first);
  return names;
}

void NameRegistry::ThrowUnknown(const std::string& name, const SourceLocation& where) const {
  const std::vector<std::string> known = NamesAndAliases();
  std::string hint = StringDistance::DidYouMean(StringDistance::ClosestNames(name, known));
  if (hint.empty())
    hint = known.empty() ? "none is registered" : "known: " + StringDistance::QuotedList(known);
  throw Error("unknown " + kindName_ + " '" + name + "'", where, hint);
}

std::string NameRegistry::TypeName(const std::type_info& type) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> readable(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return (status == 0 && readable) ? std::string(readable.get()) : std::string(type.name());
}

} // namespace Util
