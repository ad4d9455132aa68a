#pragma once

#include "GranOO/DEM/BondLaw.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace DEM {

// The laws present in a domain, by id: BondArrays::law[i] is the id of bond i's law. Id 0 is
// Plain (no law: the bond only records that two elements are tied, the cooker's output); ids
// from 1 are laws created from BondLawFactory on first use. Copying deep-copies the laws.
class BondLawTable {
public:
  static constexpr std::uint8_t Plain = 0;
  static constexpr const char* PlainName = "Plain";
  static constexpr std::uint8_t NotFound = 255;

  BondLawTable() = default;
  BondLawTable(const BondLawTable& other);
  BondLawTable& operator=(const BondLawTable& other);
  BondLawTable(BondLawTable&&) = default;
  BondLawTable& operator=(BondLawTable&&) = default;

  std::size_t Size() const { return names_.size() + 1; } // ids 0 .. Size() - 1
  const std::string& Name(std::uint8_t id) const;
  std::uint8_t Find(const std::string& name) const; // NotFound when absent
  // The id of a law, creating it (columns sized for `bonds`) when absent. An unknown name
  // throws Util::Error listing the registered laws.
  std::uint8_t Require(const std::string& name, std::size_t bonds);
  BondLaw& Get(std::uint8_t id); // id >= 1
  const BondLaw& Get(std::uint8_t id) const;
  // The law of a given class (the first of that class; nullptr when absent).
  template <class Law> Law* As() {
    for (auto& law : laws_)
      if (auto* typed = dynamic_cast<Law*>(law.get())) return typed;
    return nullptr;
  }
  template <class Law> const Law* As() const {
    return const_cast<BondLawTable*>(this)->As<Law>();
  }

  void Resize(std::size_t bonds);
  void KeepIf(const std::vector<std::uint32_t>& newIndex);
  bool operator==(const BondLawTable& other) const;

private:
  std::vector<std::string> names_;               // names_[id - 1]
  std::vector<std::unique_ptr<BondLaw>> laws_; // laws_[id - 1]
};

} // namespace DEM
