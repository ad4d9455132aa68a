// Checkpoint and restart (granoo run --checkpoint-every / --restart): a run killed by SIGKILL at
// a random moment, then restarted from its last checkpoint, ends with the same bits as the
// uninterrupted run: final state, sensor file, broken-bond log, ParaView collection and
// results, HDF5 series. Two scenes: a tension test whose beams break (boundary-condition reaction work,
// damping, the Check plugin's memory), and the same with frictional contacts between the
// broken pairs, which still overlap (friction springs carried from step to step, Verlet lists
// rebuilt after the restart). The runs are the granoo executable's, as a user starts and kills them.
#include "GranOO/DEM/DomainFile.hpp"

#include "CubicSample.hpp"
#include "SmallFileSystem.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// A beam sample of 10 x 10 x 10 spheres, Bottom clamped, Top moved by a ramp: %MOTION% is the
// Top displacement, %CONTACT% the contact plugin (or nothing).
const char* const Scene = R"(<GranOO>
  <Parameter Name="out" Value="out"/>
  <ComputeProblem TotIteration="3000" OutDir="${out}"/>
  <SampleFile File="sample.gdd"/>
  <MathFunction Id="Move">
    <RampAndConstant Limit="3000" Constant="%MOTION%"/>
  </MathFunction>
  <BoundaryCondition Id="Fix" DiscreteElement3DSetId="Bottom">
    <Displacement><Vector3D X="0" Y="0" Z="0"/></Displacement>
  </BoundaryCondition>
  <BoundaryCondition Id="Pull" DiscreteElement3DSetId="Top">
    <Displacement><Vector3D X="0" Y="0" Z="Move"/></Displacement>
  </BoundaryCondition>
  <PreProcessing>
    <PlugIn Id="ConvertBondToBeam" YoungModulus="7e10" RadiusRatio="0.6" PoissonRatio="0.3"
            FailureStress="%STRENGTH%"/>
    <PlugIn Id="ComputeOptimalTimeStep" Ratio="0.1"/>
  </PreProcessing>
  <Processing>
    <PlugIn Id="Check"/>
    <PlugIn Id="ResetLoad"/>
    <PlugIn Id="ApplyBondLoad" ComputeDeformationEnergy="yes"/>
    %CONTACT%
    <PlugIn Id="WriteSensors" IterLoop="7">
      <Sensor Type="MeanDisplacement" Set="Top"/>
      <Sensor Type="TotalForce" Set="Bottom" Id="Support"/>
      <Sensor Type="Energy"/>
    </PlugIn>
    <PlugIn Id="WriteBrokenBonds"/>
    <PlugIn Id="SaveVTK" IterLoop="500"/>
    <PlugIn Id="SaveHDF5" IterLoop="100"/>
    <PlugIn Id="ApplyLocalDamping" Coefficient="0.1"/>
    <PlugIn Id="IntegrateAccelerationLinear"/>
    <PlugIn Id="IntegrateAccelerationAngular"/>
    <PlugIn Id="ApplyBoundaryCondition"/>
  </Processing>
  <PostProcessing>
    <PlugIn Id="SaveDomain" Name="Final"/>
  </PostProcessing>
</GranOO>
)";

std::string Replaced(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Starts the granoo executable with arguments in dir (its standard error into errors, when
// given); returns its process id.
pid_t Start(const fs::path& dir, const std::vector<std::string>& arguments,
            const fs::path& errors = {}) {
  std::vector<std::string> all{GRANOO_EXECUTABLE, "run"};
  all.insert(all.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  if (!errors.empty())
    posix_spawn_file_actions_addopen(&actions, 2, errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed ? -1 : pid;
}

// The wait status of pid (blocking).
int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// The exit status, or minus the signal that ended the process.
int ExitCode(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
}

class Checkpoint : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("granoo_checkpoint_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    DEM::DiscreteDomain sample = DisorderedCubicSample(10, 5); // 1000 spheres, 2700 bonds
    AddBottomAndTop(sample, 10);
    DEM::DomainFile::Save(sample, (dir_ / "sample.gdd").string());
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  void WriteScene(const std::string& motion, const std::string& strength,
                  const std::string& contact) {
    std::ofstream(dir_ / "scene.inp") << Replaced(
        Replaced(Replaced(Scene, "%MOTION%", motion), "%STRENGTH%", strength), "%CONTACT%",
        contact);
  }

  // The uninterrupted run into "reference", and its wall time.
  double RunReference() {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(ExitCode(Wait(Start(dir_, {"scene.inp", "-D", "out=reference", "--quiet"}))), 0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // The run into "restarted", killed (SIGKILL) at a random moment after its first checkpoint,
  // then restarted from its last checkpoint; returns the checkpoint's iteration.
  std::int64_t RunKilledAndRestarted(double referenceSeconds) {
    const fs::path checkpoint = dir_ / "restarted" / "checkpoint.gdd";
    const pid_t pid = Start(dir_, {"scene.inp", "-D", "out=restarted", "--quiet",
                                   "--checkpoint-every", "250"});
    EXPECT_GT(pid, 0);
    while (!fs::exists(checkpoint) && waitpid(pid, nullptr, WNOHANG) == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::mt19937 random(std::random_device{}());
    const double delay = std::uniform_real_distribution<double>(0., 0.7)(random) * referenceSeconds;
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    Wait(pid);
    const std::int64_t iteration = DEM::DomainFile::Load(checkpoint.string()).iteration;
    std::cout << "killed " << delay << " s after the first checkpoint; restarting from iteration "
              << iteration << '\n';
    EXPECT_EQ(ExitCode(Wait(Start(dir_, {"scene.inp", "-D", "out=restarted", "--quiet",
                                         "--restart", checkpoint.string()}))),
              0);
    return iteration;
  }

  // Every frame series of Results.h5 holds the same values.
  void ExpectSameSeries() {
    for (const char* series : {"time", "elements/position", "elements/orientation",
                               "elements/velocity", "elements/angular_velocity",
                               "bonds/axial_force"}) {
      const std::vector<double> a = Series(dir_ / "reference" / "Results.h5", series);
      EXPECT_EQ(a.size() % 30, 0u) << series; // 30 frames
      EXPECT_FALSE(a.empty()) << series;
      EXPECT_TRUE(a == Series(dir_ / "restarted" / "Results.h5", series)) << series << " differs";
    }
  }

  static std::vector<double> Series(const fs::path& file, const char* name) {
    std::vector<double> values;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return values;
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return values;
  }

  void ExpectSameOutputs() {
    for (const char* file : {"Final_00003000.gdd", "Sensors.txt", "BrokenBonds.txt",
                             "Domain.pvd", "Domain_00002500.vtu", "results.json"}) {
      const std::string a = Bytes(dir_ / "reference" / file);
      EXPECT_FALSE(a.empty()) << file;
      EXPECT_TRUE(a == Bytes(dir_ / "restarted" / file)) << file << " differs";
    }
    ExpectSameSeries();
  }

  fs::path dir_;
};

TEST_F(Checkpoint, KilledTensionWithFailuresRestartsBitIdentical) {
  WriteScene("1.2e-4", "2.5e8", "");
  const double seconds = RunReference();
  const DEM::DiscreteDomain final =
      DEM::DomainFile::Load((dir_ / "reference" / "Final_00003000.gdd").string());
  ASSERT_GT(final.BrokenBondCount(), 0u) << "the scene must break bonds";
  RunKilledAndRestarted(seconds);
  ExpectSameOutputs();
}

TEST_F(Checkpoint, KilledFrictionalContactSceneRestartsBitIdentical) {
  WriteScene("1.2e-4", "2.5e8",
             R"(<PlugIn Id="ApplyContactLoad" Law="LinearSpring" Stiffness="2e6" Friction="0.3"
                        DampingRatio="0.1"/>)");
  const double seconds = RunReference();
  const DEM::DiscreteDomain final =
      DEM::DomainFile::Load((dir_ / "reference" / "Final_00003000.gdd").string());
  ASSERT_GT(final.BrokenBondCount(), 0u);
  ASSERT_GT(final.ContactCount(), 0u) << "the scene must have contacts at the end";
  RunKilledAndRestarted(seconds);
  ExpectSameOutputs();
}

// SIGTERM: the run writes its checkpoint at the end of the step, says how to continue and exits
// with 128 + 15; the restart ends as the uninterrupted run.
TEST_F(Checkpoint, TerminatedRunWritesItsCheckpointAndRestarts) {
  WriteScene("1.2e-4", "2.5e8", "");
  RunReference();
  const fs::path sensors = dir_ / "restarted" / "Sensors.txt";
  const pid_t pid = Start(dir_, {"scene.inp", "-D", "out=restarted", "--quiet",
                                 "--checkpoint-every", "100000"});
  while (!fs::exists(sensors) || fs::file_size(sensors) < 2000)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGTERM);
  EXPECT_EQ(ExitCode(Wait(pid)), 128 + SIGTERM);
  const fs::path checkpoint = dir_ / "restarted" / "checkpoint.gdd";
  const std::int64_t iteration = DEM::DomainFile::Load(checkpoint.string()).iteration;
  EXPECT_GT(iteration, 0);
  EXPECT_LT(iteration, 3000);
  EXPECT_EQ(ExitCode(Wait(Start(dir_, {"scene.inp", "-D", "out=restarted", "--quiet", "--restart",
                                       checkpoint.string()}))),
            0);
  ExpectSameOutputs();
}

// Fills the file system of path until a write fails.
void Fill(const fs::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr);
  const std::string block(4096, 'x');
  while (std::fwrite(block.data(), 1, block.size(), file) == block.size() &&
         std::fflush(file) == 0) {
  }
  std::fclose(file);
}

// A full disk during the run: the run stops with the error naming the file and the cause, the
// last checkpoint stays whole, and once space is freed the restart from it ends as the
// uninterrupted run.
TEST_F(Checkpoint, FullDiskStopsTheRunAndKeepsTheLastCheckpoint) {
  WriteScene("1.2e-4", "2.5e8", "");
  RunReference();
  const SmallFileSystem disk(dir_ / "disk", "size=16m");
  if (!disk.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const fs::path out = dir_ / "disk" / "restarted", checkpoint = out / "checkpoint.gdd";
  const fs::path errors = dir_ / "errors.txt";
  const pid_t pid = Start(dir_, {"scene.inp", "-D", "out=" + out.string(), "--quiet",
                                 "--checkpoint-every", "250"},
                          errors);
  while (!fs::exists(checkpoint) && waitpid(pid, nullptr, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  Fill(dir_ / "disk" / "filler");
  EXPECT_EQ(ExitCode(Wait(pid)), 1);
  const std::string message = Bytes(errors);
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  std::cout << "the run said: " << message;
  const std::int64_t iteration = DEM::DomainFile::Load(checkpoint.string()).iteration;
  EXPECT_LT(iteration, 3000);
  fs::remove(dir_ / "disk" / "filler");
  EXPECT_EQ(ExitCode(Wait(Start(dir_, {"scene.inp", "-D", "out=" + out.string(), "--quiet",
                                       "--restart", checkpoint.string()}))),
            0);
  fs::copy(out, dir_ / "restarted", fs::copy_options::recursive);
  ExpectSameOutputs();
}

// A read-only output folder, and an output folder removed during the run: clear errors, exit
// status 1.
TEST_F(Checkpoint, ReadOnlyOrVanishedOutputFolderIsAClearError) {
  WriteScene("1.2e-4", "2.5e8", "");
  const SmallFileSystem readOnly(dir_ / "readonly", "size=16m");
  if (!readOnly.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  ASSERT_TRUE(readOnly.MakeReadOnly());
  const fs::path errors = dir_ / "errors.txt";
  EXPECT_EQ(ExitCode(Wait(Start(dir_, {"scene.inp", "-D", "out=readonly/out", "--quiet"}, errors))),
            1);
  EXPECT_NE(Bytes(errors).find("Read-only file system"), std::string::npos) << Bytes(errors);

  const fs::path checkpoint = dir_ / "vanishing" / "checkpoint.gdd";
  const pid_t pid = Start(dir_, {"scene.inp", "-D", "out=vanishing", "--quiet",
                                 "--checkpoint-every", "250"},
                          errors);
  while (!fs::exists(checkpoint) && waitpid(pid, nullptr, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  fs::remove_all(dir_ / "vanishing");
  EXPECT_EQ(ExitCode(Wait(pid)), 1);
  EXPECT_NE(Bytes(errors).find("checkpoint.gdd"), std::string::npos) << Bytes(errors);
  std::cout << "the run said: " << Bytes(errors);
}

// Restarts that cannot continue the run are refused before anything runs.
TEST_F(Checkpoint, WrongRestartsAreRefused) {
  WriteScene("1.2e-4", "2.5e8", "");
  const fs::path errors = dir_ / "errors.txt";
  const auto refused = [&](const std::vector<std::string>& arguments, const std::string& text) {
    EXPECT_EQ(ExitCode(Wait(Start(dir_, arguments, errors))), 1) << text;
    EXPECT_NE(Bytes(errors).find(text), std::string::npos) << Bytes(errors);
  };
  refused({"scene.inp", "--quiet", "--restart", "sample.gdd"}, "is a sample, not a checkpoint");
  refused({"scene.inp", "--quiet", "--restart", "missing.gdd"}, "cannot restart from");
  refused({"scene.inp", "--quiet", "--checkpoint-every", "0"}, "is not an integer in [1, ");

  // A checkpoint of this scene, then an input with another plugin sequence, and an output
  // file cut short.
  const pid_t pid = Start(dir_, {"scene.inp", "--quiet", "--checkpoint-every", "250", "-D",
                                 "out=stopped"});
  while (!fs::exists(dir_ / "stopped" / "checkpoint.gdd") && waitpid(pid, nullptr, WNOHANG) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGKILL);
  Wait(pid);
  const std::string checkpoint = (dir_ / "stopped" / "checkpoint.gdd").string();
  std::string other = Bytes(dir_ / "scene.inp");
  other = Replaced(other, "<PlugIn Id=\"WriteBrokenBonds\"/>", "");
  std::ofstream(dir_ / "other.inp") << other;
  refused({"other.inp", "--quiet", "-D", "out=stopped", "--restart", checkpoint}, "other plugins");
  fs::resize_file(dir_ / "stopped" / "Sensors.txt", 10);
  refused({"scene.inp", "--quiet", "-D", "out=stopped", "--restart", checkpoint},
          "shorter than at the checkpoint");
}

} // namespace
