#pragma once

#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/NameRegistry.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

namespace Util {

// A run-time selection table: name (or alias) -> creator of a Base-derived object, with the
// entry's documentation and declared attributes (thesis §2.4.2, PlugInManager).
//
// Factory<Base>::Instance() is the one table per Base. Entries are normally added before main()
// by a static FactoryRegistration<Base> in each implementation's .cpp (libraries are shared, so
// every registration of a loaded library runs). Registering is not synchronised; lookups and
// Create may run concurrently once registration is over. A local Factory (not the Instance)
// can be built for tests or scoped tables.
template <class Base> class Factory {
public:
  using Creator = std::function<std::unique_ptr<Base>()>;

  struct Entry {
    std::string name;                      // canonical name, as written in the input
    std::vector<std::string> aliases;      // other accepted names
    std::string doc;                       // one line
    std::vector<AttributeSpec> attributes; // what the input element may carry
    Creator creator;
  };

  static Factory& Instance() {
    static Factory instance;
    return instance;
  }

  // A creator making a default-constructed Derived.
  template <class Derived> static Creator CreatorOf() {
    return [] { return std::unique_ptr<Base>(std::make_unique<Derived>()); };
  }

  Factory() : registry_(NameRegistry::TypeName(typeid(Base))) {}
  Factory(const Factory&) = delete;
  Factory& operator=(const Factory&) = delete;

  // Throws Util::Error (registering nothing) for a duplicate or empty name or alias, or a missing
  // creator.
  void Register(Entry entry) {
    if (!entry.creator)
      throw Error(registry_.KindName() + " '" + entry.name + "' is registered without a creator");
    registry_.Add(entry.name, entry.aliases);
    std::string name = entry.name;
    entries_.emplace(std::move(name), std::move(entry));
  }

  // The entry for a name or alias, nullptr when unknown. Valid until the next Register.
  const Entry* Find(const std::string& nameOrAlias) const {
    const std::optional<std::string> name = registry_.Canonical(nameOrAlias);
    return name ? &entries_.at(*name) : nullptr;
  }

  // The entry for a name or alias; throws an error at where suggesting the closest names.
  const Entry& Get(const std::string& nameOrAlias, const SourceLocation& where = {}) const {
    const Entry* entry = Find(nameOrAlias);
    if (entry == nullptr) registry_.ThrowUnknown(nameOrAlias, where);
    return *entry;
  }

  // A new object for a name or alias; unknown names throw as Get does.
  std::unique_ptr<Base> Create(const std::string& nameOrAlias,
                               const SourceLocation& where = {}) const {
    const Entry& entry = Get(nameOrAlias, where);
    std::unique_ptr<Base> object = entry.creator();
    if (!object)
      throw Error("the creator of " + registry_.KindName() + " '" + entry.name + "' made nothing",
                  where);
    return object;
  }

  bool Has(const std::string& nameOrAlias) const { return Find(nameOrAlias) != nullptr; }

  // Every entry, sorted by canonical name.
  std::vector<const Entry*> Entries() const {
    std::vector<const Entry*> all;
    all.reserve(entries_.size());
    for (const auto& item : entries_)
      all.push_back(&item.second);
    return all;
  }

  // How messages call an entry; the demangled Base type name until set ("plugin").
  const std::string& KindName() const { return registry_.KindName(); }
  void SetKindName(std::string kindName) { registry_.SetKindName(std::move(kindName)); }

private:
  NameRegistry registry_;
  std::map<std::string, Entry> entries_;
};

} // namespace Util
