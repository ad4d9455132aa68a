#include "MicroParameters.hpp"

#include "DefaultMicroParameters.hpp"

#include "GranOO/Util/Error.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace Lapping {

namespace {

MicroParameters Parse(std::istream& in, const std::string& source) {
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::read_json(in, tree);
  } catch (const boost::property_tree::json_parser_error& e) {
    throw Util::Error("'" + source + "' is not valid JSON: " + e.message() + " (line " +
                          std::to_string(e.line()) + ")",
                      {}, "give granoo-calibrate's calibration.json");
  }
  const auto value = [&](const std::string& key, bool positive) {
    const auto v = tree.get_optional<double>(key);
    if (!v || !std::isfinite(*v) || (positive && !(*v > 0.)))
      throw Util::Error("'" + source + "': \"" + key + "\" is missing or not " +
                            (positive ? "a positive number" : "a number"),
                        {}, "granoo-calibrate's calibration.json has young_modulus, "
                            "poisson_ratio, radius_ratio, density and failure_stress");
    return *v;
  };
  MicroParameters m;
  m.source = source;
  m.youngModulus = value("young_modulus", true);
  m.poissonRatio = value("poisson_ratio", false);
  m.radiusRatio = value("radius_ratio", true);
  m.density = value("density", true);
  m.failureStress = value("failure_stress", true);
  if (tree.get_child_optional("bending_section"))
    m.bendingSection = value("bending_section", false);
  if (!(m.bendingSection >= 0. && m.bendingSection <= 1.))
    throw Util::Error("'" + source + "': \"bending_section\" must lie in [0, 1]", {},
                      "0 reads the beams' bending moment at mid-span (the thesis), 1 at the ends");
  if (tree.get_child_optional("targets")) {
    m.macroYoungModulus = value("targets.young_modulus", true);
    m.macroPoissonRatio = value("targets.poisson_ratio", false);
  }
  if (!(m.poissonRatio > -1. && m.poissonRatio <= 0.5) ||
      !(m.macroPoissonRatio > -1. && m.macroPoissonRatio < 0.5))
    throw Util::Error("'" + source + "': a Poisson's ratio lies outside (-1, 0.5)");
  return m;
}

} // namespace

MicroParameters MicroParameters::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw Util::Error("cannot read the calibration '" + path + "'", {},
                      "give granoo-calibrate's DIR/calibration.json, or leave --calibration out "
                      "for examples/micro-parameters.json");
  return Parse(in, path);
}

MicroParameters MicroParameters::BuiltIn() {
  std::istringstream in(DefaultMicroParametersJson);
  return Parse(in, "built-in examples/micro-parameters.json");
}

} // namespace Lapping
