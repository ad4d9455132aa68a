#pragma once

#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/Factory.hpp"
#include "GranOO/Util/FactoryRegistration.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include "GranOO/DEM/StateRecord.hpp"

#include <string>

namespace DEM {

class ComputeProblem;

// A step of a simulation, scheduled by the .inp file in the PreProcessing, Processing or
// PostProcessing sequence (thesis §2.4.2, Appendix B). Every plugin is registered by name in
// Util::Factory<PlugIn> together with its declared XML attributes, so unknown attributes are
// rejected and `granoo plugins` / docs/plugins.md are generated from the declarations.
// `IterLoop` (run every n iterations, Processing only) is common to all plugins and handled by
// ComputeProblem: it is not part of a plugin's own declaration.
class PlugIn {
public:
  virtual ~PlugIn() = default;
  // Reads the plugin's attributes and child elements; they were checked against the
  // declaration before this is called. Throw Util::Error(…, element.Where(attr), hint) for a
  // non-physical value.
  virtual void ReadXml(const Util::XmlElement& element) { (void)element; }
  // Attributes accepted besides the declared ones, which depend on the element itself (the
  // parameters of the law an attribute names); checked like the declared ones.
  virtual std::vector<Util::AttributeSpec> ExtraAttributes(const Util::XmlElement& element) const {
    (void)element;
    return {};
  }
  // Called once, after the sample is loaded and all plugins are read, before any sequence runs.
  virtual void Init(ComputeProblem& problem) { (void)problem; }
  virtual void Run(ComputeProblem& problem) = 0;
  // Called on every plugin once the PostProcessing sequence has run (not after an error or an
  // interruption): a plugin completes its files there, so that a failure is the run's.
  virtual void Finish(ComputeProblem& problem) { (void)problem; }
  // Called on every plugin after a plugin removed elements (DiscreteDomain::RemoveElements):
  // one that keeps element or bond indices renumbers them with the domain's
  // LastElementRenumbering / LastBondRenumbering, or throws Util::Error when it cannot follow.
  virtual void ElementsRemoved(ComputeProblem& problem) { (void)problem; }
  // About how many bytes one Run writes to disk, for the check, before the run, that all its
  // output fits on the output filesystem; 0 for a plugin that writes nothing (or little).
  virtual double OutputBytesPerRun(const ComputeProblem& problem) const {
    (void)problem;
    return 0.;
  }

  // Checkpoint and restart (docs/checkpoint.md). A checkpoint holds the whole domain and, from
  // SaveState, what else the plugin's later Runs depend on (state carried from step to step,
  // the size of the files it appends to). A restarted run calls Restore instead of Init, on the
  // checkpoint's domain, with what SaveState wrote. The defaults suit a plugin whose Init
  // derives everything from the input and the domain: nothing saved, Init called again.
  virtual void SaveState(StateRecord& state) const { (void)state; }
  virtual void Restore(ComputeProblem& problem, const StateRecord& state) {
    (void)state;
    Init(problem);
  }
  // Why this plugin cannot be checkpointed yet (a run that asks for checkpoints is refused
  // before it starts); empty when it can.
  virtual std::string CheckpointLimitation() const { return {}; }
};

using PlugInFactory = Util::Factory<PlugIn>;

} // namespace DEM

// Registers plugin Class under Name with aliases, a one-line doc and its attributes:
//   GRANOO_REGISTER_PLUGIN(ApplyLoad, "ApplyLoad", ({"ApplyLoad3D"}),
//                          "Updates and applies the external loads (<Load> tags)", ({}));
#define GRANOO_PLUGIN_CONCAT_(a, b) a##b
#define GRANOO_PLUGIN_CONCAT(a, b) GRANOO_PLUGIN_CONCAT_(a, b)
#define GRANOO_REGISTER_PLUGIN(Class, Name, Aliases, Doc, Attributes)                              \
  namespace {                                                                                      \
  const ::Util::FactoryRegistration<::DEM::PlugIn> GRANOO_PLUGIN_CONCAT(granooPlugInRegistration_, \
                                                                        __LINE__)(                 \
      {Name, std::vector<std::string> Aliases, Doc, std::vector<::Util::AttributeSpec> Attributes, \
       ::DEM::PlugInFactory::CreatorOf<Class>()});                                                 \
  }
