#pragma once

#include "GranOO/Util/Factory.hpp"

#include <utility>

namespace Util {

// Registers one entry in Factory<Base>::Instance() when constructed. A plugin registers itself
// with one static object in its own .cpp:
//
//   namespace {
//   const Util::FactoryRegistration<DEM::PlugIn> registration({
//       "ApplyLoad3D", {"ApplyLoad"}, "Updates and applies the external loads",
//       {{"IterLoop", "int", "1", "", "run every n iterations"}},
//       Util::Factory<DEM::PlugIn>::CreatorOf<ApplyLoad3D>()});
//   }
//
// A duplicate name throws during static initialisation, which ends the program with the
// Util::Error message: duplicates are programming errors.
template <class Base> struct FactoryRegistration {
  explicit FactoryRegistration(typename Factory<Base>::Entry entry) {
    Factory<Base>::Instance().Register(std::move(entry));
  }
};

} // namespace Util
