// ApplyContactLoad: detects the contacts between elements not tied by an intact bond (crack
// closure included) with an O(N) cell grid and applies the normal repulsion of a registered
// contact law (DEM::ContactUpdate, DEM::ContactLaw), with the optional viscous damping of
// eq 4.8. <Pair> children make a pair-law table (thesis Table 4.2):
//   <PlugIn Id="ApplyContactLoad" DampingRatio="0.1">
//     <Pair First="Abrasive" Second="Silica" Law="Hertz"/>
//     <Pair First="Tool" Second="Block" Law="None"/>
//   </PlugIn>
// Place it with the force plugins (after ResetLoad).

#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/ContactUpdate.hpp"
#include "GranOO/DEM/LawParameters.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <cmath>
#include <memory>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"Law", "string", "Hertz", "",
     "contact law (granoo plugins lists them); its own attributes are accepted too"},
    {"DampingRatio", "double", "0", "",
     "damping ratio alpha of eq 4.8, c = 2 alpha sqrt(K* m1 m2 / (m1 + m2)) (thesis: 0.1), in "
     "[0, 1)"},
    {"LimitForce", "bool", "no", "",
     "never let the damped force attract (the restitution then exceeds "
     "exp(-pi alpha / sqrt(1 - alpha^2)))"},
    {"ProgressiveRupture", "bool", "yes", "",
     "a beam broken while its spheres overlap leaves a spring of zero force until they part "
     "(thesis Fig 4.7)"},
    {"Friction", "double", "0", "",
     "Coulomb friction coefficient mu with a tangential spring (not in the thesis, whose "
     "contacts are frictionless); 0: none"},
    {"TangentialStiffness", "double", "0.2857142857142857", "",
     "stiffness of the friction spring over the normal tangent stiffness, in (0, 1] (2/7: "
     "the tangential modes are no faster than the normal ones)"},
    {"Skin", "double", "0.2", "",
     "Verlet skin as a fraction of the mean radius: the pair list is rebuilt once an element "
     "has moved half of it (> 0)"},
};

// The attributes of a <Pair> row besides its law's own.
const std::vector<Util::AttributeSpec> pairSpecs = {
    {"First", "string", std::nullopt, "", "element set of one element of the pair (Global: any)"},
    {"Second", "string", std::nullopt, "", "element set of the other element"},
    {"Law", "string", std::nullopt, "", "contact law, or None: these pairs do not interact"},
    {"DampingRatio", "double", std::nullopt, "", "alpha of eq 4.8; default: the plugin's"},
    {"Friction", "double", std::nullopt, "", "Coulomb coefficient; default: the plugin's"},
};

const DEM::ContactLawFactory::Entry& LawOf(const Util::XmlElement& element) {
  return DEM::ContactLawFactory::Instance().Get(ReadString(element, attributeSpecs, "Law"),
                                                element.Where("Law"));
}

// The law of a table row: element's Law with its declared attributes, checked.
DEM::ContactPairLaw ReadLaw(const Util::XmlElement& element,
                            const DEM::ContactLawFactory::Entry& law) {
  DEM::ContactPairLaw row;
  row.law = law.name;
  const std::unique_ptr<DEM::ContactLaw> check = law.creator();
  row.parameters = DEM::ReadLawParameters(
      element, law.attributes, [&](const std::vector<double>& p) { check->CheckParameters(p); });
  return row;
}

// The checked values of DampingRatio and Friction, which the plugin and a <Pair> both take.
double CheckedDamping(double damping, const Util::XmlElement& element) {
  Require(damping >= 0. && damping < 1., element, "DampingRatio",
          "DampingRatio must lie in [0, 1), not " + Text(damping),
          "a fraction of the critical damping; 0 for none");
  return damping;
}

double CheckedFriction(double mu, const Util::XmlElement& element) {
  Require(mu >= 0. && std::isfinite(mu), element, "Friction",
          "Friction must be 0 or positive, not " + Text(mu), "e.g. 0.3; 0 for none");
  return mu;
}

DEM::ContactPairLaw ReadPair(const Util::XmlElement& pair) {
  for (const char* name : {"First", "Second", "Law"})
    if (!pair.Has(name))
      throw Util::Error(std::string("a <Pair> needs ") + name, pair.Where(),
                        "write <Pair First=\"SetA\" Second=\"SetB\" Law=\"Hertz\"/> (Law=\"None\" "
                        "for no interaction)");
  pair.CheckChildren({});
  const std::string lawName = pair.Get<std::string>("Law");
  std::vector<std::string> declared = Util::AttributeSpec::Names(pairSpecs);
  DEM::ContactPairLaw row;
  if (lawName == "None") {
    pair.CheckAttributes(declared);
    row.law = "None";
  } else {
    const DEM::ContactLawFactory::Entry& law =
        DEM::ContactLawFactory::Instance().Get(lawName, pair.Where("Law"));
    for (const std::string& name : Util::AttributeSpec::Names(law.attributes))
      declared.push_back(name);
    pair.CheckAttributes(declared);
    row = ReadLaw(pair, law);
  }
  row.first = pair.Get<std::string>("First");
  row.second = pair.Get<std::string>("Second");
  if (pair.Has("DampingRatio"))
    row.dampingRatio = CheckedDamping(pair.Get<double>("DampingRatio"), pair);
  if (pair.Has("Friction")) row.friction = CheckedFriction(pair.Get<double>("Friction"), pair);
  return row;
}

class ApplyContactLoad final : public DEM::PlugIn {
public:
  std::vector<Util::AttributeSpec> ExtraAttributes(const Util::XmlElement& element) const override {
    if (!element.Children("Pair").empty() && !element.Has("Law")) return {};
    return LawOf(element).attributes;
  }

  void ReadXml(const Util::XmlElement& element) override {
    const double damping =
        CheckedDamping(ReadDouble(element, attributeSpecs, "DampingRatio"), element);
    element.CheckChildren({"Pair"});
    std::vector<DEM::ContactPairLaw> table;
    for (const Util::XmlElement& pair : element.Children("Pair")) table.push_back(ReadPair(pair));
    // Without rows, Law is every pair's law; with rows, a written Law is the last row.
    if (table.empty() || element.Has("Law")) table.push_back(ReadLaw(element, LawOf(element)));
    DEM::ContactUpdate::Options options;
    options.dampingRatio = damping;
    options.limitForce = ReadBool(element, attributeSpecs, "LimitForce");
    options.progressiveRupture = ReadBool(element, attributeSpecs, "ProgressiveRupture");
    options.skin = ReadDouble(element, attributeSpecs, "Skin");
    options.friction = CheckedFriction(ReadDouble(element, attributeSpecs, "Friction"), element);
    options.tangentialStiffness = ReadDouble(element, attributeSpecs, "TangentialStiffness");
    Require(options.tangentialStiffness > 0. && options.tangentialStiffness <= 1., element,
            "TangentialStiffness",
            "TangentialStiffness must lie in (0, 1], not " + Text(options.tangentialStiffness),
            "2/7 = 0.2857 is the usual choice");
    Require(options.skin > 0., element, "Skin", "Skin must be positive, not " + Text(options.skin),
            "a fraction of the mean radius, e.g. 0.2");
    update_ = std::make_unique<DEM::ContactUpdate>(std::move(table), options);
  }

  void Run(DEM::ComputeProblem& problem) override {
    if (!checked_) update_->Check(problem.Domain()); // after PreProcessing made the sets
    checked_ = true;
    update_->Apply(problem.Domain());
  }

private:
  std::unique_ptr<DEM::ContactUpdate> update_;
  bool checked_ = false;
};

} // namespace

GRANOO_REGISTER_PLUGIN(ApplyContactLoad, "ApplyContactLoad", ({"ApplyContactLoad3D"}),
                       "Detects contacts between unbonded elements (Verlet list, cell grid) and "
                       "applies the normal repulsion of a contact law (Law, with that law's "
                       "attributes); <Pair First Second Law [DampingRatio] .../> children make "
                       "a pair-law table (first matching row; Law=\"None\": no interaction; "
                       "the plugin's Law, if written, is the last row)",
                       (attributeSpecs))

} // namespace Plugins
