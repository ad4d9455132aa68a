// The cooker executable: arguments, errors, JSON output, byte-identical files for a seed, and
// `granoo info` agreeing with the cooker on the metrics.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <vector>
#include <string>

#include <unistd.h>

namespace {

struct Outcome {
  int rc = -1;
  std::string out; // stdout and stderr
};

Outcome Execute(const std::string& arguments, const std::string& program = COOKER_PATH) {
  Outcome r;
  const std::string command = "'" + program + "' " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

double JsonValue(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-0-9.eE+]+)"))) return std::nan("");
  return std::stod(m[1]);
}

// The files the commands write go to a temporary folder of this process, the current one
// while the tests run (and removed after), whichever folder the binary is started from.
class TemporaryWorkingDirectory : public ::testing::Environment {
public:
  void SetUp() override {
    previous_ = std::filesystem::current_path();
    dir_ = std::filesystem::temp_directory_path() /
           ("granoo_cooker_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::filesystem::current_path(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::current_path(previous_, ignored);
    std::filesystem::remove_all(dir_, ignored);
  }

private:
  std::filesystem::path previous_, dir_;
};
const ::testing::Environment* const temporaryWorkingDirectory =
    ::testing::AddGlobalTestEnvironment(new TemporaryWorkingDirectory);

const std::string SmallBox = "box --size 0.01 0.01 0.01 --count 800 ";
// Large enough for the parallel loops (compacted elements above DEM::ParallelThreshold = 2048).
const std::string ParallelBox = "box --size 0.01 0.01 0.01 --count 2000 ";

} // namespace

TEST(CookerCommand, HelpListsTheShapesAndOptions) {
  const Outcome r = Execute("--help");
  EXPECT_EQ(r.rc, 0);
  for (const char* word : {"cooker cylinder", "cooker box", "--dispersion", "--method dynamic|growth",
                           "--seed", "--threads", "--json", "lattice", "chain"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  EXPECT_EQ(Execute("cylinder --help").rc, 0);
  EXPECT_EQ(Execute("").rc, 1); // no command: usage and failure
}

TEST(CookerCommand, BadArgumentsGiveClearErrors) {
  struct Bad {
    std::string arguments, message;
  };
  const Bad cases[] = {
      {"cylinder --length -0.02 --radius 0.0025 --count 1000 --out x.gdd", "--length must be positive"},
      {"cylinder --length 0.02 --radius 0 --count 1000 --out x.gdd", "--radius must be positive"},
      {"box --size 0.01 -1 0.01 --count 1000 --out x.gdd", "--size must be positive"},
      {"box --size 0.01 0.01 0.01 --count 20 --out x.gdd", "--count 20 is too small for this box"},
      {"cylinder --length 0.02 --radius 0.0001 --count 100 --out x.gdd", "too small for this cylinder"},
      {"box --size 0.01 0.01 0.01 --count 1 --out x.gdd", "--count must be at least 2"},
      {"box --size 0.01 0.01 0.01 --count 12.5 --out x.gdd",
       "option --count: '12.5' is not an integer in \\[1, 2000000000\\]"},
      {"sphere --radius 0.01 --count 1000 --out x.gdd", "unknown shape or command 'sphere'"},
      {"lattice sphere --count 1000 --out x.gdd", "unknown shape 'sphere'"},
      {"box --size 0.01 0.01 0.01 --count 1000 --dispersion 1.5 --out x.gdd", "--dispersion must be in \\[0, 1\\]"},
      {"box --size 0.01 0.01 0.01 --count 1000 --method magic --out x.gdd", "unknown --method 'magic'"},
      {"box --size 0.01 0.01 0.01 --count 1000 --seed -3 --out x.gdd", "option --seed: '-3' is not an integer in \\[0, "},
      {"box --size 0.01 0.01 0.01 --count 1000 --threads 0 --out x.gdd", "option --threads: '0' is not an integer in \\[1, 4096\\]"},
      {"box --size 0.01 0.01 0.01 --count 1000 --colour red --out x.gdd", "unknown option '--colour'"},
      {"box --size 0.01 0.01 0.01 --count 1000", "missing option --out"},
      {"box --size 0.01 0.01 --count 1000 --out x.gdd", "option --size needs 3 value"},
      {"cylinder --length abc --radius 0.0025 --count 1000 --out x.gdd", "'abc' is not a number"},
      {"box --size 0.01 0.01 0.01 --count 1000 --method growth --target-coordination 0 --out x.gdd",
       "--target-coordination must be a number in \\(0, 12\\), got 0"},
      {"box --size 0.01 0.01 0.01 --count 1000 --method growth --target-coordination 12 --out x.gdd",
       "--target-coordination must be a number in \\(0, 12\\), got 12"},
      {"box --size 0.01 0.01 0.01 --count 1000 --method growth --target-coordination x --out x.gdd",
       "'x' is not a number"},
      {"box --size 0.01 0.01 0.01 --count 1000 --target-coordination 5 --out x.gdd",
       "--target-coordination needs --method growth"},
      {"box --size 0.01 0.01 0.01 --count 1000 --periodic xw --out x.gdd",
       "--periodic 'xw' does not name axes"},
      {"box --size 0.01 0.01 0.01 --count 1000 --periodic xz --method dynamic --out x.gdd",
       "--periodic compacts by radius growth"},
      {"cylinder --length 0.01 --radius 0.0025 --count 1000 --periodic x --out x.gdd",
       "unknown option '--periodic' for cooker cylinder"},
      // 8.5 kB per element: 8.5 PB, refused up front with what it would need.
      {"cylinder --length 0.02 --radius 0.0025 --count 1e12 --out x.gdd",
       "cooking 1e12 elements would need about 8.5 PB of memory; this machine has .* available"},
  };
  for (const Bad& b : cases) {
    const Outcome r = Execute(b.arguments);
    EXPECT_EQ(r.rc, 1) << b.arguments << "\n" << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("cooker: error: .*" + b.message)))
        << b.arguments << "\n" << r.out;
  }
}

TEST(CookerCommand, SameSeedGivesTheSameFileWhateverTheThreads) {
  const Outcome a = Execute(ParallelBox + "--seed 3 --threads 1 --out same_a.gdd");
  const Outcome b = Execute(ParallelBox + "--seed 3 --threads 1 --out same_b.gdd");
  const Outcome c = Execute(ParallelBox + "--seed 3 --threads 2 --out same_c.gdd");
  const Outcome d = Execute(ParallelBox + "--seed 4 --threads 1 --out same_d.gdd");
  ASSERT_EQ(a.rc, 0) << a.out;
  ASSERT_EQ(b.rc, 0) << b.out;
  ASSERT_EQ(c.rc, 0) << c.out;
  ASSERT_EQ(d.rc, 0) << d.out;
  const std::string bytes = Bytes("same_a.gdd");
  EXPECT_GT(bytes.size(), 10000u);
  EXPECT_TRUE(bytes == Bytes("same_b.gdd")) << "same seed, same threads: different files";
  EXPECT_TRUE(bytes == Bytes("same_c.gdd")) << "same seed, 1 and 2 threads: different files";
  EXPECT_FALSE(bytes == Bytes("same_d.gdd")) << "another seed gave the same file";
}

TEST(CookerCommand, GrowthMethodIsReproducibleToo) {
  const std::string args = "cylinder --length 0.01 --radius 0.0025 --count 2000 --method growth --seed 9 ";
  ASSERT_EQ(Execute(args + "--threads 1 --out growth_a.gdd").rc, 0);
  ASSERT_EQ(Execute(args + "--threads 2 --out growth_b.gdd").rc, 0);
  EXPECT_TRUE(Bytes("growth_a.gdd") == Bytes("growth_b.gdd"));
}

// Thesis §3.6.6: the badly compacted samples stop at coordination 5. The bonds (gaps below 1% of a
// radius) slightly outnumber the overlapping contacts the stop counts; the fully compacted
// growth sample of the same seed has clearly more, and a larger volume fraction.
TEST(CookerCommand, TargetCoordinationStopsTheCompactionEarly) {
  const std::string args = "cylinder --length 0.01 --radius 0.0025 --count 1500 --method growth "
                           "--seed 2 --threads 1 --json ";
  const Outcome bad = Execute(args + "--target-coordination 5 --out early.gdd");
  const Outcome full = Execute(args + "--out full.gdd");
  ASSERT_EQ(bad.rc, 0) << bad.out;
  ASSERT_EQ(full.rc, 0) << full.out;
  EXPECT_GE(JsonValue(bad.out, "coordination"), 5.);
  EXPECT_LT(JsonValue(bad.out, "coordination"), 5.5);
  EXPECT_GT(JsonValue(full.out, "coordination"), JsonValue(bad.out, "coordination") + 0.4);
  EXPECT_GT(JsonValue(full.out, "volume_fraction"), JsonValue(bad.out, "volume_fraction"));
  EXPECT_EQ(JsonValue(bad.out, "elements"), 1500.);
}

TEST(CookerCommand, JsonHasTheMetricsAndGranooInfoAgrees) {
  const Outcome r = Execute(SmallBox + "--seed 5 --json --out json_box.gdd");
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const char* key : {"elements", "bonds", "coordination", "volume_fraction",
                          "interior_volume_fraction", "anisotropy", "anisotropy_noise", "steps",
                          "seconds"})
    EXPECT_FALSE(std::isnan(JsonValue(r.out, key))) << key << "\n" << r.out;
  EXPECT_EQ(JsonValue(r.out, "elements"), 800.);
  EXPECT_NE(r.out.find("\"xMin\": "), std::string::npos);
  EXPECT_NE(r.out.find("\"zMax\": "), std::string::npos);
  EXPECT_NEAR(JsonValue(r.out, "coordination"), 2. * JsonValue(r.out, "bonds") / 800., 1e-9);
#ifdef GRANOO_PATH
  const Outcome info = Execute("info json_box.gdd --json", GRANOO_PATH);
  ASSERT_EQ(info.rc, 0) << info.out;
  for (const char* key : {"coordination", "volume_fraction", "interior_volume_fraction",
                          "anisotropy", "anisotropy_noise"})
    EXPECT_NEAR(JsonValue(info.out, key), JsonValue(r.out, key),
                1e-9 * std::abs(JsonValue(r.out, key)))
        << key;
  EXPECT_NE(info.out.find("\"shape\": \"box\""), std::string::npos) << info.out;
#endif
}

TEST(CookerCommand, PeriodicBoxKeepsItsCellAndGranooInfoShowsIt) {
  const Outcome r = Execute(SmallBox + "--periodic xz --json --out periodic.gdd");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("\"yMin\": "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"xMin\": "), std::string::npos) << r.out; // no face across a period
#ifdef GRANOO_PATH
  const Outcome info = Execute("info periodic.gdd", GRANOO_PATH);
  ASSERT_EQ(info.rc, 0) << info.out;
  EXPECT_TRUE(std::regex_search(info.out, std::regex("periodic: +xz, cell from \\(-0.005, "
                                                     "-0.005, -0.005\\), periods \\(0.01, 0, "
                                                     "0.01\\)")))
      << info.out;
#endif
}

TEST(CookerCommand, CylinderHasItsFaceSets) {
  const Outcome r = Execute("cylinder --length 0.01 --radius 0.0025 --count 800 --json --out sets_cyl.gdd");
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const char* set : {"\"xMin\": ", "\"xMax\": ", "\"radius\": {"})
    EXPECT_NE(r.out.find(set), std::string::npos) << set << "\n" << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\"sets\": \\{\"radius\": [1-9]")));
}

TEST(CookerCommand, ChainAndLatticeStillWork) {
  Outcome r = Execute("chain --count 4 --radius 0.001 --out chain.gdd --json");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("\"bonds\": 3"), std::string::npos) << r.out;
  r = Execute("lattice cylinder --length 0.02 --radius 0.0025 --count 500 --out lattice_cyl.gdd");
  EXPECT_EQ(r.rc, 0) << r.out;
  r = Execute("lattice box --size 0.01 0.01 0.01 --count 500 --out lattice_box.gdd --json");
  EXPECT_EQ(r.rc, 0) << r.out;
}

#ifdef GRANOO_PATH
TEST(CookerCommand, ThePeriodicLappingBlocksRunTogether) {
  // The lapping plugins on one periodic block (cooker box --periodic xz, 10 mm cube, silica
  // beams): a tool plane under it sliding along x, frictional Hertz contacts, the top layer
  // (yMax) as the unidirectional wall under a preload, wear detection with deletion, the
  // abraded surface, the sensors, the crack log and the crisis snapshots, for 600 steps. The
  // preload presses the block onto the tool: at the end the tool carries a contact force, the
  // wall has only gone down, and the surface facing the tool lies at the bottom of the block.
  ASSERT_EQ(Execute(SmallBox + "--periodic xz --out lapping.gdd").rc, 0);
  std::ofstream("lapping.inp") << R"(<GranOO Version="1.0">
 <SampleFile File="lapping.gdd"/>
 <ComputeProblem TotIteration="600" OutDir="lapping-out"/>
 <PreProcessing>
  <PlugIn Id="ConvertBondToBeam" YoungModulus="280e9" RadiusRatio="0.65" PoissonRatio="0.3"
          FailureStress="280e6"/>
  <PlugIn Id="CreatePlane" Set="Tool" PointY="-0.005" NormalY="1"/>
  <PlugIn Id="SetVelocity" Set="Tool" VelocityX="0.24"/>
  <PlugIn Id="ComputeOptimalTimeStep" Ratio="0.1"/>
 </PreProcessing>
 <Processing>
  <PlugIn Id="Check"/>
  <PlugIn Id="ResetLoad"/>
  <PlugIn Id="ApplyBondLoad"/>
  <PlugIn Id="ApplyContactLoad" Law="Hertz" YoungModulus="72.5e9" PoissonRatio="0.17"
          DampingRatio="0.1" Friction="0.3"/>
  <PlugIn Id="DetectWear" Remove="yes"/>
  <PlugIn Id="DetectSurface"/>
  <PlugIn Id="WriteSensors"><Sensor Type="ContactForce" Set="Tool"/>
    <Sensor Type="MeanPosition" Set="AbradedSurface"/><Sensor Type="SetSize" Set="Wear"/>
    <Sensor Type="LargestStressRatio"/></PlugIn>
  <PlugIn Id="WriteBrokenBonds"/>
  <PlugIn Id="SaveOnEvent" Format="gdd" MinSpacing="100"/>
  <PlugIn Id="IntegrateAccelerationLinear"/>
  <PlugIn Id="IntegrateAccelerationAngular"/>
  <PlugIn Id="ApplyTopWall" Set="yMax" Preload="2000"/>
 </Processing>
</GranOO>
)";
  const Outcome run = Execute("run lapping.inp --threads 1", GRANOO_PATH);
  ASSERT_EQ(run.rc, 0) << run.out;
  std::ifstream sensors("lapping-out/Sensors.txt");
  std::string header, line, last;
  std::getline(sensors, header);
  long rows = 0;
  while (std::getline(sensors, line)) last = line, ++rows;
  EXPECT_EQ(rows, 600);
  EXPECT_NE(header.find("Tool_NormalForce[N]"), std::string::npos) << header;
  std::vector<double> v;
  std::stringstream fields(last);
  for (std::string f; std::getline(fields, f, '\t');) v.push_back(std::stod(f));
  ASSERT_EQ(v.size(), 2u + 3u + 3u + 1u + 1u);
  EXPECT_GT(v[2], 0.) << "the tool carries no contact force"; // Tool_NormalForce
  // The surface seen from the tool: the bottom layer and the grains seen through its gaps,
  // in the lowest quarter of the block (its centres are about 0.6 mm, one radius, above it).
  EXPECT_LT(v[6], -0.0025) << "the surface is not the bottom of the block"; // PositionY
  EXPECT_GT(v[6], -0.005);
  EXPECT_TRUE(std::ifstream("lapping-out/BrokenBonds.txt").good());
  EXPECT_TRUE(std::ifstream("lapping-out/Event.txt").good());
  EXPECT_NE(run.out.find("top_wall_displacement"), std::string::npos) << run.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.out, m, std::regex("top_wall_displacement = ([-0-9.eE+]+)")))
      << run.out;
  EXPECT_LE(std::stod(m[1]), 0.);
}
#endif
