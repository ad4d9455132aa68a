// Parallel equals serial: a bonded sample above every OpenMP threshold of the step (elements >
// 4096, bonds > 2048: ResetLoad, ApplyBondLoad's bond and gather passes, ApplyLocalDamping,
// ApplyBoundaryCondition, the integrators) run through the real plugins at 1, 2 and 3 threads.
// Every per-element quantity is computed by one thread in a fixed order whatever the thread
// count (bonds evaluated independently, each element gathering its bonds in adjacency order),
// so positions, velocities, orientations and forces after 100 steps are bit-identical across
// thread counts; the energies are sums over per-thread partial sums, whose grouping changes
// with the thread count: bit-identical for the same count, within 1e-12 across counts.
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Plugins/StandardPlugIns.hpp"

#include "CubicSample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const char* const Input = R"(<GranOO>
  <ComputeProblem TotIteration="100" OutDir="OUT"/>
  <SampleFile File="sample.gdd"/>
  <Load Id="Pull" DiscreteElement3DSetId="Top">
    <TotalForce><Vector3D X="0" Y="0" Z="50"/></TotalForce>
  </Load>
  <BoundaryCondition Id="Fix" DiscreteElement3DSetId="Bottom">
    <Displacement><Vector3D X="0" Y="0" Z="0"/></Displacement>
  </BoundaryCondition>
  <PreProcessing>
    <PlugIn Id="ConvertBondToBeam" YoungModulus="7e10" RadiusRatio="0.6" PoissonRatio="0.3"/>
    <PlugIn Id="ComputeOptimalTimeStep" Ratio="0.1"/>
  </PreProcessing>
  <Processing>
    <PlugIn Id="Check"/>
    <PlugIn Id="ResetLoad"/>
    <PlugIn Id="ApplyLoad"/>
    <PlugIn Id="ApplyBondLoad" ComputeDeformationEnergy="yes"/>
    <PlugIn Id="ApplyLocalDamping" Coefficient="0.2"/>
    <PlugIn Id="IntegrateAccelerationLinear"/>
    <PlugIn Id="IntegrateAccelerationAngular"/>
    <PlugIn Id="ApplyBoundaryCondition"/>
  </Processing>
</GranOO>
)";

class ParallelDeterminism : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_FALSE(Plugins::StandardPlugInNames().empty()); // keeps the plugins linked
    dir_ = fs::temp_directory_path() / ("granoo_parallel_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    DEM::DiscreteDomain sample = DisorderedCubicSample(17, 3); // 4913 elements, 13872 bonds
    AddBottomAndTop(sample, 17);
    DEM::DomainFile::Save(sample, (dir_ / "sample.gdd").string());
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // The final domain of the run on `threads` threads.
  DEM::DiscreteDomain Run(int threads) {
    const fs::path out = dir_ / ("out" + std::to_string(threads) + "_" + std::to_string(runs_++));
    std::string text = Input;
    text.replace(text.find("OUT"), 3, out.string());
    const fs::path input = dir_ / "case.inp";
    std::ofstream(input) << text;
    DEM::ComputeProblem::Options options;
    options.threads = threads;
    options.quiet = true;
    DEM::ComputeProblem problem(input.string(), options);
    problem.Execute();
    return problem.Domain();
  }

  fs::path dir_;
  int runs_ = 0;
};

void ExpectSameState(const DEM::DiscreteDomain& a, const DEM::DiscreteDomain& b, int threads) {
  const DEM::ElementArrays &ea = a.Elements(), &eb = b.Elements();
  ASSERT_EQ(ea.Size(), eb.Size());
  for (const auto& [name, va, vb] :
       {std::tuple{"position", &ea.position, &eb.position},
        std::tuple{"velocity", &ea.velocity, &eb.velocity},
        std::tuple{"angular velocity", &ea.angularVelocity, &eb.angularVelocity},
        std::tuple{"force", &ea.force, &eb.force}, std::tuple{"torque", &ea.torque, &eb.torque}})
    EXPECT_TRUE(va->x == vb->x && va->y == vb->y && va->z == vb->z)
        << name << " differs at " << threads << " threads";
  EXPECT_TRUE(ea.orientation.w == eb.orientation.w && ea.orientation.x == eb.orientation.x &&
              ea.orientation.y == eb.orientation.y && ea.orientation.z == eb.orientation.z)
      << "orientation differs at " << threads << " threads";
  EXPECT_EQ(a.Bonds().axialForce, b.Bonds().axialForce) << threads << " threads";
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

} // namespace

TEST_F(ParallelDeterminism, OneTwoAndThreeThreadsGiveTheSameStep) {
  const DEM::DiscreteDomain serial = Run(1);
  // The run moved: the bonds are loaded and the clock advanced.
  ASSERT_EQ(serial.iteration, 100);
  double largest = 0.;
  for (double f : serial.Bonds().axialForce) largest = std::max(largest, std::abs(f));
  ASSERT_GT(largest, 0.);
  for (int threads : {2, 3}) {
    const DEM::DiscreteDomain parallel = Run(threads);
    ExpectSameState(parallel, serial, threads);
    const DEM::EnergyAccount &p = parallel.energy, &s = serial.energy;
    for (const auto& [name, x, y] :
         {std::tuple{"kinetic", p.kineticLinear + p.kineticAngular,
                     s.kineticLinear + s.kineticAngular},
          std::tuple{"tension", p.tension, s.tension}, std::tuple{"bending", p.bending, s.bending},
          std::tuple{"torsion", p.torsion, s.torsion},
          std::tuple{"external work", p.externalWork, s.externalWork}})
      EXPECT_LE(Relative(x, y), 1e-12) << name << " at " << threads << " threads";
    // The same thread count again: the same bits, energies included.
    const DEM::DiscreteDomain again = Run(threads);
    ExpectSameState(again, parallel, threads);
    EXPECT_EQ(again.energy.tension, parallel.energy.tension);
    EXPECT_EQ(again.energy.bending, parallel.energy.bending);
    EXPECT_EQ(again.energy.externalWork, parallel.energy.externalWork);
  }
}
