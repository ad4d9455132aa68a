#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/MathFunction.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

namespace DEM {

// One scalar of a <Vector3D>/<Quaternion3D>/<Rotation3D>: a number, or the Id of a
// <MathFunction> evaluated at the current iteration or time (thesis §2.7, Appendix B).
struct ScalarInput {
  double constant = 0.;
  const Util::MathFunction* function = nullptr;
};

// <Load Id DiscreteElement3DSetId><TotalForce><Vector3D X Y Z/></TotalForce></Load>: a total
// force spread equally over the set's elements (thesis §2.7, Appendix B; eq 3.10).
struct LoadInput {
  std::string id, setId;
  std::array<ScalarInput, 3> totalForce;
};

// <BoundaryCondition Id DiscreteElement3DSetId><Displacement><Vector3D …/>
// [<Quaternion3D Qx Qy Qz Qreal/> | <Rotation3D X Y Z/>]</Displacement></BoundaryCondition>:
// displacement from the initial position and rotation from the initial orientation imposed on
// every element of the set. The rotation is about the set's initial centroid, so a face turns
// as a rigid body (Appendices F-G); Rotation3D is a rotation vector in rad (our extension,
// convenient for ramps); a missing rotation leaves orientations free.
struct BoundaryConditionInput {
  std::string id, setId;
  std::array<ScalarInput, 3> displacement;
  // Bits X = 1, Y = 2, Z = 4 of the position components imposed (<Displacement Free="YZ">
  // leaves Y and Z of the rigid placement to the dynamics: a plate the face slides on). With
  // free components the orientations are free too, even under an imposed rotation (then only
  // the imposed components follow the rotated placement: a frictionless rotating plate).
  std::uint8_t prescribedAxes = 7;
  std::optional<std::array<ScalarInput, 4>> quaternion; // Qx, Qy, Qz, Qreal
  std::optional<std::array<ScalarInput, 3>> rotationVector;
};

// Runs an .inp file (thesis §2.4.2, Appendix B; its command line is GranOO::Run's
// Run::Main, `granoo run`): reads it, loads the sample, runs the
// PreProcessing sequence once, the Processing sequence TotIteration times (each plugin every
// IterLoop iterations) and the PostProcessing sequence once. Errors in the input stop it before
// any simulation, with file, line and attribute.
//
// Input conventions (decisions where the thesis's Appendix B is silent or misprinted;
// docs/input-reference.md):
//  * The root is <GranOO>; the thesis's misprint <Gran00> is accepted, a DOCTYPE is ignored.
//  * <ComputeProblem TotIteration OutDir [TimeStep]/>: OutDir is relative to the current
//    directory. Without TimeStep the sample's stored step is kept unless a PreProcessing plugin
//    (ComputeOptimalTimeStep) sets domain.timeStep; after PreProcessing it must be finite and
//    > 0 whenever TotIteration > 0.
//  * <SampleFile File/> is relative to the directory of the .inp file; without it the domain
//    starts empty.
//  * <Load>/<BoundaryCondition> name their set with DiscreteElement3DSetId (the thesis) or its
//    alias DiscreteElementSet, not both; "Cylinder-xMax" finds the sample's "xMax".
//  * A -D override naming no parameter of the input is an error (a likely typo).
//  * Clock: a run starts at iteration 0, time 0 (a restart at its checkpoint's). The plugins
//    of iteration n see domain.iteration == n and domain.time == n·dt; the clock advances after the Processing
//    sequence, so PostProcessing sees TotIteration and TotIteration·dt.
//  * Processing plugin p runs at the iterations n with n % IterLoop(p) == 0 (0, n, 2n, ...).
class ComputeProblem {
public:
  struct Options {
    std::map<std::string, std::string> parameters; // -D name=value
    int threads = 0;                               // 0 = OpenMP default
    bool quiet = false;                            // no progress line, fewer messages
    // Checkpoint and restart (docs/checkpoint.md): OutDir/checkpoint.gdd is written atomically
    // every checkpointEvery iterations (0: never) and, when it is set, on SIGINT or SIGTERM,
    // after which Execute returns early (InterruptedBy()). A restartFile continues the run it
    // was written by, from its iteration.
    std::int64_t checkpointEvery = 0;
    std::string restartFile;
  };

  ComputeProblem(const std::string& inputFile, Options options);
  ~ComputeProblem();
  void Execute(); // throws Util::Error
  // What Execute does before it writes anything: the input, the sample (or the checkpoint), the
  // plugins' checks and the disk space, without creating OutDir or running a plugin.
  void Check();

  DiscreteDomain& Domain() { return domain_; }
  const DiscreteDomain& Domain() const { return domain_; }
  const std::string& InputFile() const { return inputFile_; }
  const std::string& SampleFile() const { return sampleFile_; } // resolved; empty if none
  const std::string& OutDir() const { return outDir_; }         // created before plugins run
  std::string OutputPath(const std::string& fileName) const;    // OutDir/fileName
  std::int64_t TotalIterations() const { return totalIterations_; }
  bool Quiet() const { return options_.quiet; }
  // True while Restore, not Init, starts the plugins (a run continued from a checkpoint).
  bool Restarting() const { return !options_.restartFile.empty(); }
  std::string CheckpointPath() const { return OutputPath("checkpoint.gdd"); }
  // The signal (SIGINT, SIGTERM) that stopped the last Execute after its checkpoint, or 0.
  int InterruptedBy() const { return interruptedBy_; }

  const Util::MathFunction& Function(const std::string& id) const;
  double Evaluate(const ScalarInput& input) const; // at the domain's iteration and time
  Eigen::Vector3d Evaluate(const std::array<ScalarInput, 3>& input) const;
  const std::vector<LoadInput>& Loads() const { return loads_; }
  const std::vector<BoundaryConditionInput>& BoundaryConditions() const { return conditions_; }

  // Results of post-processing: written to OutDir/results.json at the end and printed.
  void SetResult(const std::string& key, double value);
  void SetResult(const std::string& key, const std::string& value);
  const std::map<std::string, std::string>& Results() const { return results_; } // JSON texts

  // State that plugins of this problem share (e.g. the equivalent cylinder of
  // UpdateDiscreteShape read by WriteSensors): one default-constructed T per problem, made on
  // first use, destroyed with the problem. Not thread-safe: plugins run one at a time.
  template <class T> T& Service() {
    std::shared_ptr<void>& slot = services_[std::type_index(typeid(T))];
    if (!slot) slot = std::make_shared<T>();
    return *static_cast<T*>(slot.get());
  }

private:
  struct ScheduledPlugIn {
    std::string name;
    int iterLoop = 1;
    std::unique_ptr<PlugIn> plugin;
    Util::SourceLocation where; // the <PlugIn> element, for run-time errors
  };
  void Read();
  void RunSequence(std::vector<ScheduledPlugIn>& sequence, bool everyIterLoop);
  void WriteResults() const;
  void CheckDiskSpace() const;
  void CheckCheckpointing() const;
  RunState ReadAndCheck(); // the checkpoint's run state when restarting
  // call(plugin) (Init, Restore or Finish), its errors naming the plugin and its line.
  template <class Call>
  void CallPlugIn(ScheduledPlugIn& scheduled, const char* failed, Call call);
  // The sequences whose plugins a checkpoint saves, with their names: {name, &sequence}.
  template <class Self> static auto CheckpointedPhases(Self& self) {
    return std::array{std::pair{"Processing", &self.processing_},
                      std::pair{"PostProcessing", &self.postProcessing_}};
  }
  void RunProcessing();
  void WriteCheckpoint() const;
  RunState LoadCheckpoint();
  static std::string StateKey(const char* phase, std::size_t index, const ScheduledPlugIn& p);
  std::string PlugInNames() const;

  std::string inputFile_;
  Options options_;
  DiscreteDomain domain_;
  std::string outDir_;
  std::int64_t totalIterations_ = 0;
  std::map<std::string, std::unique_ptr<Util::MathFunction>> functions_;
  std::vector<LoadInput> loads_;
  std::vector<BoundaryConditionInput> conditions_;
  std::vector<ScheduledPlugIn> preProcessing_, processing_, postProcessing_;
  std::map<std::string, std::string> results_;
  std::map<std::string, std::string> resultDisplay_; // "key = value" texts for stdout
  Util::SourceLocation computeProblemWhere_;         // the <ComputeProblem> element
  std::string sampleFile_;                           // resolved path; empty without a sample
  std::map<std::type_index, std::shared_ptr<void>> services_;
  int interruptedBy_ = 0;
  RunState restartState_; // the checkpoint's, read with its domain by Read
};

} // namespace DEM
