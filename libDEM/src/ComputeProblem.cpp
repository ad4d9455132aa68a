#include "GranOO/DEM/ComputeProblem.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Json.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/StateRecord.hpp"
#include "GranOO/Util/Logger.hpp"
#include "GranOO/Util/ProgressBar.hpp"
#include "GranOO/Util/ResourceLimits.hpp"
#include "GranOO/Util/StopSignals.hpp"
#include "GranOO/Util/StringDistance.hpp"
#include "GranOO/Util/XmlDocument.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <system_error>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace DEM {

namespace fs = std::filesystem;
using Util::Error;
using Util::SourceLocation;
using Util::StringDistance;
using Util::XmlElement;

namespace {

// Options::threads for the duration of Execute only: the caller's OpenMP setting is restored
// afterwards (also when Execute throws), so a library user keeps their own.
class ThreadCountScope {
public:
  explicit ThreadCountScope(int threads) : set_(threads > 0) {
#ifdef _OPENMP
    previous_ = omp_get_max_threads();
    if (set_) omp_set_num_threads(threads);
#endif
  }
  ~ThreadCountScope() {
#ifdef _OPENMP
    if (set_) omp_set_num_threads(previous_);
#endif
  }
  ThreadCountScope(const ThreadCountScope&) = delete;
  ThreadCountScope& operator=(const ThreadCountScope&) = delete;

private:
  bool set_;
  int previous_ = 1;
};

// The root element. "Gran00" is an OCR misprint of "GranOO" in the thesis's Appendix B.8,
// accepted so that the B.8 listing reads as printed (its <!DOCTYPE> is ignored, like any
// DOCTYPE; docs/input-reference.md).
const char* const RootName = "GranOO";
const char* const MisprintedRootName = "Gran00";

// The attribute naming the element set of a <Load>/<BoundaryCondition>: the thesis's name and a
// shorter alias accepted as well (exactly one of them).
const char* const SetAttribute = "DiscreteElement3DSetId";
const char* const SetAttributeAlias = "DiscreteElementSet";

const std::vector<std::string>& RootChildren() {
  static const std::vector<std::string> names{
      "Parameter",     "ComputeProblem", "SampleFile", "PreProcessing",    "Processing",
      "PostProcessing", "MathFunction",  "Load",       "BoundaryCondition"};
  return names;
}

std::string WithHint(const std::string& first, const std::string& second) {
  if (first.empty()) return second;
  if (second.empty()) return first;
  return first + ' ' + second;
}

// "did you mean 'a'?" among candidates, empty when nothing is close.
std::string Suggest(const std::string& word, const std::vector<std::string>& candidates) {
  return StringDistance::DidYouMean(StringDistance::ClosestNames(word, candidates));
}

std::string NumberText(double value) { return Util::StringConversion::ToText(value); }
// The only child called name, or nothing; a second one is an error at its line.
std::optional<XmlElement> UniqueChild(const XmlElement& parent, const std::string& name,
                                      bool required) {
  const std::vector<XmlElement> found = parent.Children(name);
  if (found.size() > 1)
    throw Error("a second <" + name + "> inside <" + parent.Name() + ">", found[1].Where(),
                "the first is on line " + std::to_string(found[0].Line()) +
                    "; write it only once");
  if (found.empty()) {
    if (required) parent.RequiredChild(name); // throws, naming the parent and its line
    return std::nullopt;
  }
  return found.front();
}

// Reads every attribute once (with ${name} substitution) so that an undefined parameter is
// reported wherever it is written, even in an attribute nobody else reads. <Parameter> values
// directly under the root are literal and are skipped.
void SubstituteAll(const XmlElement& element, bool isRoot) {
  for (const std::string& attribute : element.AttributeNames())
    (void)element.Get<std::string>(attribute);
  for (const XmlElement& child : element.Children()) {
    if (isRoot && child.Name() == "Parameter") continue;
    SubstituteAll(child, false);
  }
}

// Converts a declared attribute by its declared type so that "1.e9x" fails here with the
// line, even before the plugin reads it.
void CheckDeclaredType(const XmlElement& element, const Util::AttributeSpec& spec) {
  if (!element.Has(spec.name)) return;
  if (spec.type == "double") (void)element.Get<double>(spec.name);
  else if (spec.type == "int") (void)element.Get<int>(spec.name);
  else if (spec.type == "long") (void)element.Get<long>(spec.name);
  else if (spec.type == "bool") (void)element.Get<bool>(spec.name);
  else (void)element.Get<std::string>(spec.name);
}

std::string SpecDescription(const Util::AttributeSpec& spec) {
  std::string text = spec.type.empty() ? std::string("value") : spec.type;
  if (!spec.unit.empty()) text += " in " + spec.unit;
  if (!spec.doc.empty()) text += ": " + spec.doc;
  return text;
}

// <Displacement Free="YZ">: the letters of the components left free; bits of the others.
std::uint8_t ReadPrescribedAxes(const XmlElement& displacement) {
  if (!displacement.Has("Free")) return 7;
  const std::string free = displacement.Get<std::string>("Free");
  std::uint8_t axes = 7;
  for (char c : free) {
    const std::size_t axis = std::string("XYZ").find(static_cast<char>(std::toupper(c)));
    if (axis == std::string::npos)
      throw Error("Free=\"" + free + "\" names '" + std::string(1, c) + "', not an axis",
                  displacement.Where("Free"), "Free lists the free components: X, Y and/or Z");
    axes &= static_cast<std::uint8_t>(~(1u << axis));
  }
  if (axes == 0)
    throw Error("Free=\"" + free + "\" frees every component", displacement.Where("Free"),
                "a condition imposes at least one component: remove the BoundaryCondition instead");
  return axes;
}

} // namespace

// ----------------------------------------------------------------------------- construction

ComputeProblem::ComputeProblem(const std::string& inputFile, Options options)
    : inputFile_(inputFile), options_(std::move(options)) {
  PlugInFactory::Instance().SetKindName("plugin");
}

ComputeProblem::~ComputeProblem() = default;

// ----------------------------------------------------------------------------- reading

void ComputeProblem::Read() {
  functions_.clear();
  loads_.clear();
  conditions_.clear();
  preProcessing_.clear();
  processing_.clear();
  postProcessing_.clear();
  results_.clear();
  resultDisplay_.clear();
  sampleFile_.clear();

  const Util::XmlDocument document = Util::XmlDocument::Load(inputFile_, options_.parameters);
  const XmlElement root = document.Root();
  if (root.Name() != RootName && root.Name() != MisprintedRootName)
    throw Error("the root element is <" + root.Name() + ">, not <" + RootName + ">", root.Where(),
                "wrap the input in <GranOO Version=\"1.0\"> ... </GranOO>");
  root.CheckAttributes({"Version"});
  root.CheckChildren(RootChildren());

  // A -D naming no parameter of the file is most likely a typo: refuse it.
  const std::vector<std::string> unused = document.UnusedOverrides();
  if (!unused.empty()) {
    std::vector<std::string> known;
    for (const auto& [name, value] : document.Parameters())
      if (std::find(unused.begin(), unused.end(), name) == unused.end()) known.push_back(name);
    throw Error("-D " + unused.front() + " names no parameter of the input",
                SourceLocation{document.File(), 0, {}, {}},
                WithHint(Suggest(unused.front(), known),
                         known.empty() ? std::string("the input uses no ${...} parameter")
                                       : "its parameters: " + StringDistance::QuotedList(known)));
  }
  SubstituteAll(root, true);

  // <ComputeProblem TotIteration OutDir [TimeStep]/>
  const XmlElement general = *UniqueChild(root, "ComputeProblem", true);
  general.CheckAttributes({"TotIteration", "OutDir", "TimeStep"});
  general.CheckChildren({});
  computeProblemWhere_ = general.Where();
  const long total = general.Get<long>("TotIteration");
  if (total < 0)
    throw Error("TotIteration must be zero or positive, not " + std::to_string(total),
                general.Where("TotIteration"));
  totalIterations_ = total;
  outDir_ = general.Get<std::string>("OutDir");
  if (outDir_.empty())
    throw Error("OutDir is empty", general.Where("OutDir"),
                "give a directory, relative to the current directory or absolute");
  std::optional<double> timeStep;
  if (general.Has("TimeStep")) {
    timeStep = general.Get<double>("TimeStep");
    if (!(*timeStep > 0.))
      throw Error("the time step must be positive, not " + NumberText(*timeStep),
                  general.Where("TimeStep"), "TimeStep is in seconds, e.g. 1e-10");
  }

  // <MathFunction Id> (read first: loads and boundary conditions refer to them by Id).
  for (const XmlElement& element : root.Children("MathFunction")) {
    std::unique_ptr<Util::MathFunction> function = Util::MathFunction::FromXml(element);
    const std::string id = function->Id();
    if (functions_.count(id))
      throw Error("a second MathFunction '" + id + "'", element.Where("Id"),
                  "every MathFunction Id must be unique");
    functions_.emplace(id, std::move(function));
  }
  std::vector<std::string> functionIds;
  for (const auto& [id, function] : functions_) functionIds.push_back(id);

  const auto readScalar = [&](const XmlElement& element, const std::string& attribute) {
    ScalarInput input;
    const std::string text = element.Get<std::string>(attribute);
    if (const std::optional<double> number = Util::StringConversion::ToDouble(text)) {
      input.constant = *number;
      return input;
    }
    const auto found = functions_.find(Util::StringConversion::Trim(text));
    if (found == functions_.end())
      throw Error("'" + text + "' is neither a number nor the Id of a <MathFunction>",
                  element.Where(attribute),
                  WithHint(Suggest(text, functionIds),
                           functionIds.empty()
                               ? std::string("the input defines no MathFunction")
                               : "MathFunction Ids: " + StringDistance::QuotedList(functionIds)));
    input.function = found->second.get();
    return input;
  };
  const auto readVector = [&](const XmlElement& parent, const std::string& name,
                              const std::vector<std::string>& components, bool required) {
    std::vector<ScalarInput> values;
    const std::optional<XmlElement> element = UniqueChild(parent, name, required);
    if (!element) return values;
    element->CheckAttributes(components);
    element->CheckChildren({});
    for (const std::string& component : components) values.push_back(readScalar(*element, component));
    return values;
  };
  const auto readSetId = [](const XmlElement& element) {
    const bool primary = element.Has(SetAttribute), alias = element.Has(SetAttributeAlias);
    if (primary && alias)
      throw Error("both " + std::string(SetAttribute) + " and " + SetAttributeAlias + " are given",
                  element.Where(SetAttributeAlias), "write only one of them");
    return element.Get<std::string>(alias ? SetAttributeAlias : SetAttribute);
  };

  // Set ids are checked against the sample once it is loaded.
  struct SetReference {
    std::string setId;
    SourceLocation where;
  };
  std::vector<SetReference> setReferences;
  const auto setWhere = [](const XmlElement& element) {
    return element.Where(element.Has(SetAttributeAlias) ? SetAttributeAlias : SetAttribute);
  };

  // <Load Id DiscreteElement3DSetId><TotalForce><Vector3D X Y Z/></TotalForce></Load>
  std::set<std::string> loadIds;
  for (const XmlElement& element : root.Children("Load")) {
    element.CheckAttributes({"Id", SetAttribute, SetAttributeAlias});
    element.CheckChildren({"TotalForce"});
    LoadInput load;
    load.id = element.Get<std::string>("Id");
    if (!loadIds.insert(load.id).second)
      throw Error("a second Load '" + load.id + "'", element.Where("Id"),
                  "every Load Id must be unique");
    load.setId = readSetId(element);
    const XmlElement totalForce = *UniqueChild(element, "TotalForce", true);
    totalForce.CheckAttributes({});
    totalForce.CheckChildren({"Vector3D"});
    const std::vector<ScalarInput> force = readVector(totalForce, "Vector3D", {"X", "Y", "Z"}, true);
    std::copy(force.begin(), force.end(), load.totalForce.begin());
    setReferences.push_back({load.setId, setWhere(element)});
    loads_.push_back(std::move(load));
  }

  // <BoundaryCondition Id DiscreteElement3DSetId><Displacement [Free="YZ"]><Vector3D/>
  //   [<Quaternion3D Qx Qy Qz Qreal/> | <Rotation3D X Y Z/>]</Displacement></BoundaryCondition>
  std::set<std::string> conditionIds;
  for (const XmlElement& element : root.Children("BoundaryCondition")) {
    element.CheckAttributes({"Id", SetAttribute, SetAttributeAlias});
    element.CheckChildren({"Displacement"});
    BoundaryConditionInput condition;
    condition.id = element.Get<std::string>("Id");
    if (!conditionIds.insert(condition.id).second)
      throw Error("a second BoundaryCondition '" + condition.id + "'", element.Where("Id"),
                  "every BoundaryCondition Id must be unique");
    condition.setId = readSetId(element);
    const XmlElement displacement = *UniqueChild(element, "Displacement", true);
    displacement.CheckAttributes({"Free"});
    condition.prescribedAxes = ReadPrescribedAxes(displacement);
    displacement.CheckChildren({"Vector3D", "Quaternion3D", "Rotation3D"});
    const std::vector<ScalarInput> move =
        readVector(displacement, "Vector3D", {"X", "Y", "Z"}, true);
    std::copy(move.begin(), move.end(), condition.displacement.begin());
    const std::optional<XmlElement> quaternionElement =
        UniqueChild(displacement, "Quaternion3D", false);
    const std::optional<XmlElement> rotationElement =
        UniqueChild(displacement, "Rotation3D", false);
    if (quaternionElement && rotationElement)
      throw Error("both <Quaternion3D> and <Rotation3D> are given", rotationElement->Where(),
                  "impose the rotation once: <Quaternion3D> (line " +
                      std::to_string(quaternionElement->Line()) + ") or <Rotation3D>");
    if (quaternionElement) {
      const std::vector<ScalarInput> q =
          readVector(displacement, "Quaternion3D", {"Qx", "Qy", "Qz", "Qreal"}, true);
      std::array<ScalarInput, 4> quaternion;
      std::copy(q.begin(), q.end(), quaternion.begin());
      bool constant = true;
      double norm2 = 0.;
      for (const ScalarInput& c : quaternion) {
        constant = constant && c.function == nullptr;
        norm2 += c.constant * c.constant;
      }
      if (constant && !(norm2 > 1e-24))
        throw Error("the quaternion is zero", quaternionElement->Where(),
                    "the identity (no rotation) is Qx=\"0\" Qy=\"0\" Qz=\"0\" Qreal=\"1\"");
      condition.quaternion = quaternion;
    }
    if (rotationElement) {
      const std::vector<ScalarInput> r =
          readVector(displacement, "Rotation3D", {"X", "Y", "Z"}, true);
      std::array<ScalarInput, 3> rotation;
      std::copy(r.begin(), r.end(), rotation.begin());
      condition.rotationVector = rotation;
    }
    setReferences.push_back({condition.setId, setWhere(element)});
    conditions_.push_back(std::move(condition));
  }

  // <PreProcessing>, <Processing>, <PostProcessing>: ordered <PlugIn Id [IterLoop] .../>.
  const PlugInFactory& factory = PlugInFactory::Instance();
  const auto readPhase = [&](const std::string& phaseName, bool processing,
                             std::vector<ScheduledPlugIn>& sequence) {
    const std::optional<XmlElement> phase = UniqueChild(root, phaseName, false);
    if (!phase) return;
    phase->CheckAttributes({});
    phase->CheckChildren({"PlugIn"});
    for (const XmlElement& element : phase->Children("PlugIn")) {
      const std::string id = element.Get<std::string>("Id");
      const PlugInFactory::Entry& entry = factory.Get(id, element.Where("Id"));
      ScheduledPlugIn scheduled;
      scheduled.plugin = factory.Create(entry.name, element.Where("Id"));
      std::vector<Util::AttributeSpec> specs = entry.attributes;
      const std::vector<Util::AttributeSpec> extra = scheduled.plugin->ExtraAttributes(element);
      specs.insert(specs.end(), extra.begin(), extra.end());
      std::vector<std::string> declared = Util::AttributeSpec::Names(specs);
      const bool declaresIterLoop =
          std::find(declared.begin(), declared.end(), "IterLoop") != declared.end();
      if (!processing && element.Has("IterLoop") && !declaresIterLoop)
        throw Error("IterLoop only applies to the plugins of <Processing>",
                    element.Where("IterLoop"),
                    "a <" + phaseName + "> plugin runs exactly once; remove IterLoop");
      declared.insert(declared.begin(), "Id");
      if (processing && !declaresIterLoop) declared.insert(declared.begin() + 1, "IterLoop");
      element.CheckAttributes(declared);
      for (const Util::AttributeSpec& spec : specs) {
        if (spec.IsRequired() && !element.Has(spec.name))
          throw Error("required attribute of plugin '" + entry.name + "' is missing",
                      element.Where(spec.name),
                      "add " + spec.name + "=\"...\" (" + SpecDescription(spec) + ") on line " +
                          std::to_string(element.Line()));
        CheckDeclaredType(element, spec);
      }
      scheduled.name = entry.name;
      scheduled.where = element.Where();
      if (processing) {
        scheduled.iterLoop = element.Get<int>("IterLoop", 1);
        if (scheduled.iterLoop < 1)
          throw Error("IterLoop must be at least 1, not " + std::to_string(scheduled.iterLoop),
                      element.Where("IterLoop"), "IterLoop=\"n\" runs the plugin every n iterations");
      }
      try {
        scheduled.plugin->ReadXml(element);
      } catch (const Error&) {
        throw;
      } catch (const std::exception& failure) {
        throw Error("plugin '" + entry.name + "' cannot read its element: " + failure.what(),
                    element.Where());
      }
      sequence.push_back(std::move(scheduled));
    }
  };
  readPhase("PreProcessing", false, preProcessing_);
  readPhase("Processing", true, processing_);
  readPhase("PostProcessing", false, postProcessing_);

  // <SampleFile File/>: relative to the directory of the input file. Without it the domain
  // starts empty (a PreProcessing plugin may build it).
  if (const std::optional<XmlElement> sample = UniqueChild(root, "SampleFile", false)) {
    sample->CheckAttributes({"File"});
    sample->CheckChildren({});
    const std::string written = sample->Get<std::string>("File");
    fs::path path(written);
    if (path.is_relative()) path = fs::path(inputFile_).parent_path() / path;
    sampleFile_ = path.lexically_normal().string();
    std::error_code status;
    if (!fs::exists(path, status))
      throw Error("sample file '" + sampleFile_ + "' not found", sample->Where("File"),
                  "a relative File is read from the directory of the input file");
    if (fs::is_directory(path, status))
      throw Error("sample file '" + sampleFile_ + "' is a directory", sample->Where("File"),
                  "give the path of a .gdd file");
    try {
      if (!Restarting()) domain_ = DomainFile::Load(sampleFile_); // a restart reads its checkpoint
    } catch (const Error& failure) {
      std::string message = "cannot load sample file '" + sampleFile_ + "': " + failure.Message();
      if (failure.Where().line > 0) message += " (line " + std::to_string(failure.Where().line) + ")";
      throw Error(message, sample->Where("File"),
                  WithHint(failure.Hint(), "is it a .gdd file written by GranOO?"));
    } catch (const std::exception& failure) {
      throw Error("cannot load sample file '" + sampleFile_ + "': " + failure.what(),
                  sample->Where("File"), "is it a .gdd file written by GranOO?");
    }
  } else {
    domain_ = DiscreteDomain();
  }
  if (Restarting()) restartState_ = LoadCheckpoint();

  // The set ids of loads and boundary conditions must exist in the sample ("Cylinder-xMax"
  // finds "xMax", see DiscreteDomain::GetElementSet).
  std::vector<std::string> setIds{DiscreteDomain::GlobalSetId};
  for (const auto& [id, set] : domain_.ElementSets()) setIds.push_back(id);
  for (const SetReference& reference : setReferences)
    if (!domain_.HasElementSet(reference.setId))
      throw Error("no element set '" + reference.setId + "' in the sample", reference.where,
                  WithHint(Suggest(reference.setId, setIds),
                           "sets of " + (sampleFile_.empty() ? std::string("the empty domain")
                                                              : "'" + sampleFile_ + "'") +
                               ": " + StringDistance::QuotedList(setIds)));

  // A new run starts its clock at iteration 0, time 0 (the sample is its initial state). The
  // time step is TimeStep when given, else the sample's, and a PreProcessing plugin
  // (ComputeOptimalTimeStep) may set it. A restart goes on with the checkpoint's clock.
  if (Restarting()) return;
  domain_.iteration = 0;
  domain_.time = 0.;
  if (timeStep) domain_.timeStep = *timeStep;
}

// ----------------------------------------------------------------------------- running

void ComputeProblem::RunSequence(std::vector<ScheduledPlugIn>& sequence, bool everyIterLoop) {
  for (ScheduledPlugIn& scheduled : sequence) {
    if (everyIterLoop && domain_.iteration % scheduled.iterLoop != 0) continue;
    try {
      const std::uint64_t removals = domain_.Removals();
      scheduled.plugin->Run(*this);
      if (domain_.Removals() != removals) // every plugin follows the renumbering
        for (auto* phase : {&preProcessing_, &processing_, &postProcessing_})
          for (ScheduledPlugIn& other : *phase) other.plugin->ElementsRemoved(*this);
    } catch (const Error& failure) {
      if (!failure.Where().file.empty()) throw;
      throw Error("plugin '" + scheduled.name + "' failed at iteration " +
                      std::to_string(domain_.iteration) + ": " + failure.Message(),
                  scheduled.where, failure.Hint());
    } catch (const std::exception& failure) {
      throw Error("plugin '" + scheduled.name + "' failed at iteration " +
                      std::to_string(domain_.iteration) + ": " + failure.what(),
                  scheduled.where);
    }
  }
}

void ComputeProblem::Execute() {
  const ThreadCountScope threads(options_.threads);
  interruptedBy_ = 0;
  // Everything is read and validated before anything runs.
  const RunState state = ReadAndCheck();
  const bool verbose = !options_.quiet;
  if (verbose && !sampleFile_.empty())
    Util::Log(Util::Logger::Level::Info)
        << (Restarting() ? "checkpoint '" + options_.restartFile : "sample '" + sampleFile_)
        << "': " << domain_.ElementCount() << " elements, " << domain_.BondCount() << " bonds";

  // OutDir is relative to the current directory (the thesis: "relative or absolute").
  std::error_code status;
  fs::create_directories(outDir_, status);
  if (status || !fs::is_directory(outDir_)) {
    SourceLocation where = computeProblemWhere_;
    where.attribute = "OutDir";
    throw Error("cannot create the output directory '" + outDir_ + "'" +
                    (status ? ": " + status.message() : std::string()),
                where, "check the path and its permissions");
  }

  if (Restarting()) {
    // PreProcessing ran before the checkpoint: its effects are in the checkpoint's domain.
    for (const auto& [phase, sequence] : CheckpointedPhases(*this))
      for (std::size_t k = 0; k < sequence->size(); ++k) {
        const StateRecord& record = state.at(StateKey(phase, k, (*sequence)[k]));
        CallPlugIn((*sequence)[k], "cannot restart",
                    [&](PlugIn& p) { p.Restore(*this, record); });
      }
  } else {
    for (auto* sequence : {&preProcessing_, &processing_, &postProcessing_})
      for (ScheduledPlugIn& scheduled : *sequence)
        CallPlugIn(scheduled, "cannot start", [&](PlugIn& p) { p.Init(*this); });
    RunSequence(preProcessing_, false);
  }

  if (totalIterations_ > 0 && !(std::isfinite(domain_.timeStep) && domain_.timeStep > 0.)) {
    SourceLocation where = computeProblemWhere_;
    where.attribute = "TimeStep";
    throw Error("no valid time step after PreProcessing (" + NumberText(domain_.timeStep) + " s)",
                where,
                "write TimeStep=\"...\" (s) or run ComputeOptimalTimeStep3D in <PreProcessing>");
  }
  if (verbose && totalIterations_ > domain_.iteration)
    Util::Log(Util::Logger::Level::Info)
        << totalIterations_ - domain_.iteration << " iterations of "
        << NumberText(domain_.timeStep) << " s";

  RunProcessing();
  if (interruptedBy_ != 0) return;

  RunSequence(postProcessing_, false);
  for (auto* sequence : {&preProcessing_, &processing_, &postProcessing_})
    for (ScheduledPlugIn& scheduled : *sequence)
      CallPlugIn(scheduled, "cannot finish", [&](PlugIn& p) { p.Finish(*this); });
  WriteResults();
  if (verbose)
    for (const auto& [key, value] : resultDisplay_) std::cout << key << " = " << value << '\n';
  std::cout.flush();
}

void ComputeProblem::Check() {
  const ThreadCountScope threads(options_.threads);
  (void)ReadAndCheck();
}

RunState ComputeProblem::ReadAndCheck() {
  Read();
  CheckCheckpointing();
  CheckDiskSpace(); // before anything is written
  return std::move(restartState_);
}

void ComputeProblem::RunProcessing() {
  const std::int64_t every = options_.checkpointEvery;
  // SIGINT and SIGTERM, while a run that writes checkpoints is in this loop, only set a flag:
  // the loop writes its checkpoint at the end of the step, then stops.
  const Util::StopSignals signals(every > 0);
  Util::ProgressBar::Options progressOptions;
  progressOptions.quiet = options_.quiet;
  Util::ProgressBar progress(totalIterations_, progressOptions);
  for (std::int64_t n = domain_.iteration; n < totalIterations_; ++n) {
    // Clock convention: the plugins of iteration n see domain.iteration == n and
    // domain.time == n·dt (the state at the start of the step); the clock advances after the
    // whole Processing sequence has run.
    RunSequence(processing_, true);
    domain_.iteration += 1;
    domain_.time += domain_.timeStep;
    progress.Update(n + 1);
    if (every == 0) continue;
    const int signal = Util::StopSignals::Requested();
    if (domain_.iteration % every == 0 || signal != 0) WriteCheckpoint();
    if (signal != 0) {
      interruptedBy_ = signal;
      break;
    }
  }
  progress.Finish();
}

template <class Call>
void ComputeProblem::CallPlugIn(ScheduledPlugIn& scheduled, const char* failed, Call call) {
  try {
    call(*scheduled.plugin);
  } catch (const Error& failure) {
    if (!failure.Where().file.empty()) throw;
    throw Error("plugin '" + scheduled.name + "' " + failed + ": " + failure.Message(),
                scheduled.where, failure.Hint());
  } catch (const std::exception& failure) {
    throw Error("plugin '" + scheduled.name + "' " + failed + ": " + failure.what(),
                scheduled.where);
  }
}

// ----------------------------------------------------------------------------- checkpoints

std::string ComputeProblem::StateKey(const char* phase, std::size_t index,
                                     const ScheduledPlugIn& scheduled) {
  return std::string(phase) + '.' + std::to_string(index) + '.' + scheduled.name;
}

// The plugins a checkpoint has state for, in order: a restart needs the same.
std::string ComputeProblem::PlugInNames() const {
  std::string names;
  for (const auto& [phase, sequence] : CheckpointedPhases(*this))
    for (const ScheduledPlugIn& scheduled : *sequence)
      names += (names.empty() ? "" : " ") + scheduled.name;
  return names;
}

// A run that writes or reads checkpoints must be able to save the state of every plugin that
// runs after PreProcessing.
void ComputeProblem::CheckCheckpointing() const {
  if (options_.checkpointEvery == 0 && !Restarting()) return;
  for (const auto& [phase, sequence] : CheckpointedPhases(*this))
    for (const ScheduledPlugIn& scheduled : *sequence)
      if (const std::string why = scheduled.plugin->CheckpointLimitation(); !why.empty())
        throw Error("plugin '" + scheduled.name + "' cannot be checkpointed: " + why,
                    scheduled.where, "run without --checkpoint-every and --restart");
}

void ComputeProblem::WriteCheckpoint() const {
  RunState state;
  StateRecord& problem = state["ComputeProblem"];
  problem.PutText("plugins", PlugInNames());
  problem.PutText("input", inputFile_);
  for (const auto& [key, value] : results_) {
    problem.PutText("result " + key, value);
    problem.PutText("display " + key, resultDisplay_.at(key));
  }
  for (const auto& [phase, sequence] : CheckpointedPhases(*this))
    for (std::size_t k = 0; k < sequence->size(); ++k)
      (*sequence)[k].plugin->SaveState(state[StateKey(phase, k, (*sequence)[k])]);
  DomainFile::Save(domain_, CheckpointPath(), DomainFile::Compression::None, &state);
}

RunState ComputeProblem::LoadCheckpoint() {
  const std::string& file = options_.restartFile;
  RunState state;
  try {
    domain_ = DomainFile::Load(file, &state);
  } catch (const Error& failure) {
    throw Error("cannot restart from '" + file + "': " + failure.Message(), failure.Where(),
                failure.Hint());
  }
  const auto problem = state.find("ComputeProblem");
  if (problem == state.end())
    throw Error("'" + file + "' is a sample, not a checkpoint", SourceLocation{file, 0, {}, {}},
                "a checkpoint is the OutDir/checkpoint.gdd of a run with --checkpoint-every; "
                "to start from a sample, name it in <SampleFile>");
  const std::string written = problem->second.Text("plugins");
  if (written != PlugInNames())
    throw Error("the checkpoint was written by a run with other plugins",
                SourceLocation{file, 0, {}, {}},
                "its Processing and PostProcessing plugins are '" + written + "', those of '" +
                    inputFile_ + "' are '" + PlugInNames() +
                    "': restart with the input that wrote it");
  for (const auto& [name, text] : problem->second.texts) // results set before the checkpoint
    if (name.compare(0, 7, "result ") == 0) {
      const std::string key = name.substr(7);
      results_[key] = text;
      resultDisplay_[key] = problem->second.Text("display " + key);
    }
  if (domain_.iteration > totalIterations_)
    throw Error("the checkpoint is at iteration " + std::to_string(domain_.iteration) +
                    ", beyond TotIteration " + std::to_string(totalIterations_),
                SourceLocation{file, 0, {}, {}}, "give a TotIteration of at least its iteration");
  for (const auto& [phase, sequence] : CheckpointedPhases(*this)) // stateless ones saved none
    for (std::size_t k = 0; k < sequence->size(); ++k) state[StateKey(phase, k, (*sequence)[k])];
  return state;
}

// The output of the whole run, from each plugin's estimate per Run and its number of runs,
// against the free space of OutDir: an IterLoop too small for the run's length is refused
// before it fills the disk, naming the plugin that writes most.
void ComputeProblem::CheckDiskSpace() const {
  double total = 0., largest = -1.;
  const ScheduledPlugIn* heaviest = nullptr;
  double heaviestRuns = 0., heaviestBytes = 0.;
  for (const auto* sequence : {&preProcessing_, &processing_, &postProcessing_})
    for (const ScheduledPlugIn& scheduled : *sequence) {
      const double runs = sequence != &processing_
                              ? 1.
                              : std::ceil(static_cast<double>(totalIterations_) /
                                          static_cast<double>(scheduled.iterLoop));
      const double bytes = scheduled.plugin->OutputBytesPerRun(*this);
      total += runs * bytes;
      if (runs * bytes > largest)
        largest = runs * bytes, heaviest = &scheduled, heaviestRuns = runs, heaviestBytes = bytes;
    }
  if (options_.checkpointEvery > 0) // the new checkpoint beside the old one while it is written
    total += 2. * DomainFile::EstimatedSize(domain_, DomainFile::Encoding::Binary,
                                            DomainFile::Estimate::Running);
  try {
    Util::ResourceLimits::RequireDisk(
        total, outDir_, "this run",
        "give it a larger IterLoop (or fewer TotIteration), or free space in OutDir");
  } catch (const Error& e) {
    if (!heaviest || largest <= 0.) throw;
    std::ostringstream runs;
    runs << std::setprecision(3) << heaviestRuns;
    throw Error(e.Message() + ": plugin '" + heaviest->name + "' alone " + runs.str() +
                    " times " + Util::ResourceLimits::Bytes(heaviestBytes),
                heaviest->where, e.Hint());
  }
}

// ----------------------------------------------------------------------------- accessors

std::string ComputeProblem::OutputPath(const std::string& fileName) const {
  return (fs::path(outDir_) / fileName).string();
}

const Util::MathFunction& ComputeProblem::Function(const std::string& id) const {
  const auto found = functions_.find(id);
  if (found != functions_.end()) return *found->second;
  std::vector<std::string> ids;
  for (const auto& [known, function] : functions_) ids.push_back(known);
  throw Error("no MathFunction '" + id + "'", SourceLocation{inputFile_, 0, {}, {}},
              WithHint(Suggest(id, ids), ids.empty() ? std::string("the input defines none")
                                                     : "defined: " + StringDistance::QuotedList(ids)));
}

double ComputeProblem::Evaluate(const ScalarInput& input) const {
  return input.function ? input.function->ValueAt(domain_.iteration, domain_.time)
                        : input.constant;
}

Eigen::Vector3d ComputeProblem::Evaluate(const std::array<ScalarInput, 3>& input) const {
  return {Evaluate(input[0]), Evaluate(input[1]), Evaluate(input[2])};
}

// ----------------------------------------------------------------------------- results

void ComputeProblem::SetResult(const std::string& key, double value) {
  if (key.empty()) throw Error("a result needs a non-empty key");
  // JSON has no NaN or infinity: such a result is written as null.
  results_[key] = std::isfinite(value) ? NumberText(value) : std::string("null");
  resultDisplay_[key] = NumberText(value);
}

void ComputeProblem::SetResult(const std::string& key, const std::string& value) {
  if (key.empty()) throw Error("a result needs a non-empty key");
  results_[key] = Util::Json::String(value);
  resultDisplay_[key] = value;
}

void ComputeProblem::WriteResults() const {
  std::ostringstream json;
  json << "{";
  bool first = true;
  for (const auto& [key, value] : results_) {
    json << (first ? "\n  " : ",\n  ") << Util::Json::String(key) << ": " << value;
    first = false;
  }
  json << (first ? "}\n" : "\n}\n");

  // Atomic: a reader never sees a half-written results.json.
  Util::WriteFileAtomically(OutputPath("results.json"), json.str());
}

} // namespace DEM
