// SetPeriodicity: makes the domain periodic along some of X, Y, Z (docs/model.md, "Periodic
// domains"): along those axes the domain repeats with the given period, and bonds and contacts
// join the nearest images. A sample cooked with `cooker box --periodic` carries its box
// already; this plugin sets or changes it from the .inp.

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/PeriodicBox.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Logger.hpp"

#include <array>
#include <cmath>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Axes", "string", std::nullopt, "",
     "the periodic axes, e.g. \"xz\" (letters x, y, z; \"\" makes the domain aperiodic)"},
    {"LowerX", "double", "0", "m", "lower corner of the periodic cell, X"},
    {"LowerY", "double", "0", "m", "lower corner of the periodic cell, Y"},
    {"LowerZ", "double", "0", "m", "lower corner of the periodic cell, Z"},
    {"LengthX", "double", "0", "m", "period along X (> 0 when X is periodic)"},
    {"LengthY", "double", "0", "m", "period along Y (> 0 when Y is periodic)"},
    {"LengthZ", "double", "0", "m", "period along Z (> 0 when Z is periodic)"},
};

class SetPeriodicity final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    const std::string axes = ReadString(element, attributeSpecs, "Axes");
    const auto periodic = DEM::PeriodicBox::ParseAxes(axes);
    Require(periodic.has_value(), element, "Axes", "'" + axes + "' does not name axes",
            "use the letters x, y and z, each once: Axes=\"xz\"");
    box_.periodic = *periodic;
    where_ = element.Where("Axes");
    const std::array<const char*, 3> lower{"LowerX", "LowerY", "LowerZ"};
    const std::array<const char*, 3> length{"LengthX", "LengthY", "LengthZ"};
    for (int a = 0; a < 3; ++a) {
      box_.lower[a] = ReadDouble(element, attributeSpecs, lower[a]);
      box_.length[a] = ReadDouble(element, attributeSpecs, length[a]);
      Require(std::isfinite(box_.lower[a]), element, lower[a], "the corner is not finite", "in m");
      Require(!box_.periodic[a] || (box_.length[a] > 0. && std::isfinite(box_.length[a])),
              element, length[a], "a periodic axis needs a positive finite period",
              "the period is the cell's edge along that axis, in m");
    }
  }

  void Run(DEM::ComputeProblem& problem) override {
    try {
      problem.Domain().SetPeriodicity(box_);
    } catch (const Util::Error& e) {
      throw Util::Error(e.Message(), where_, e.Hint());
    }
    if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info)
          << "SetPeriodicity: periodic along '" << box_.Axes() << "'";
  }

private:
  DEM::PeriodicBox box_;
  Util::SourceLocation where_;
};

} // namespace

GRANOO_REGISTER_PLUGIN(SetPeriodicity, "SetPeriodicity", ({}),
                       "Makes the domain periodic along some of X, Y, Z: bonds and contacts "
                       "join the nearest images",
                       (attributeSpecs))

} // namespace Plugins
