#include "GranOO/DEM/StorageBytes.hpp"

#include "GranOO/DEM/DiscreteDomain.hpp"

namespace DEM {

namespace {

// Entry size and capacity in bytes of every array `arrays` visits.
template <class Arrays> std::pair<std::size_t, std::size_t> Sizes(const Arrays& arrays) {
  std::size_t entry = 0, held = 0;
  arrays.ForEachArray([&](const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    entry += sizeof(T), held += v.capacity() * sizeof(T);
  });
  return {entry, held};
}

} // namespace

StorageBytes StorageBytes::Of(const DiscreteDomain& domain) {
  using Adjacency = DiscreteDomain::Adjacency;
  StorageBytes s;
  const auto [element, elementHeld] = Sizes(domain.Elements());
  const auto [bond, bondHeld] = Sizes(domain.Bonds());
  s.perElement = element + sizeof(decltype(Adjacency::start)::value_type);
  s.perBond = bond + 2 * (sizeof(decltype(Adjacency::bond)::value_type) +
                          sizeof(decltype(Adjacency::second)::value_type));
  s.held = elementHeld + bondHeld;
  const BondLawTable& laws = domain.Bonds().laws;
  for (std::size_t id = 1; id < laws.Size(); ++id) {
    const BondLaw& law = laws.Get(static_cast<std::uint8_t>(id));
    s.perBond += law.ColumnCount() * sizeof(double);
    for (std::size_t c = 0; c < law.ColumnCount(); ++c)
      s.held += law.Column(c).capacity() * sizeof(double);
  }
  return s;
}

} // namespace DEM
