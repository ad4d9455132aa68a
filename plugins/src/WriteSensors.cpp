// WriteSensors (WriteSensors3D): the numerical sensors of thesis §2.6.3, one row per run in the
// tab-separated file OutDir/Sensors.txt. Child elements choose the columns:
//
//   <PlugIn Id="WriteSensors" IterLoop="100">
//     <Sensor Type="MeanDisplacement" Set="xMax"/>          xMax_DisplacementX[m] ... Z
//     <Sensor Type="TotalForce" Set="xMin" Id="Support"/>   Support_ForceX[N] ... Z
//     <Sensor Type="Energy"/>                               Energy_Kinetic[J] ...
//   </PlugIn>
//
// Types: MeanDisplacement (mean x - x0 of the set, m), MeanRotation (rotation vector of the
// mean orientation change q q0^-1 of the set, rad), TotalForce (sum of the forces, N),
// TotalTorque (sum of the torques plus the moments of the forces about the set's current
// centroid, N.m), Energy (kinetic, strain tension/bending/torsion/spring and external work, J;
// the strain terms need ApplyBondLoad ComputeDeformationEnergy="yes"), BrokenBonds (count in a
// bond set, default Global), EquivalentLength and EquivalentRadius (m, the cylinder of the last
// UpdateDiscreteShape, else computed from the sets xMin/xMax/radius when the sample has them,
// else NaN), ElasticProperties (E_M in Pa and nu_M of eqs 3.11-3.12 so far, the thesis's
// Fig 3.12, for a tension along X pulled by the <Load> of attribute Load, default the first,
// between the sets xMin/xMax/radius; NaN while dL = 0), and, for sets that may change during
// the run (read at every row; empty or absent: 0, or NaN for a mean), MeanPosition (mean
// centre, m: the height of a surface), SetSize (element count: the wear count of a Wear set)
// and ContactForce (over the contacts with an element in the set: the sum and the largest of
// their normal forces, N, and their count; Set="Global": every contact), and
// LargestStressRatio (of the intact bonds: 1 breaks). Id prefixes the columns; by default it
// is the Set ("Global" for BrokenBonds without one), "Energy" for Energy, "Cylinder" for the
// equivalent cylinder, "Tension" for ElasticProperties and "Bonds" for LargestStressRatio. The
// first two columns
// are always Iteration[-] and Time[s].
//
// Placement: right after the force plugins (ApplyBondLoad, ApplyLoad) and before
// ApplyLocalDamping and the integrators. Then the positions (x_n), the forces (f_n, what the
// elements received; the reaction of a support is its opposite), the strain energies and the
// Time column all refer to step n; the kinetic energy is that of the last integration (n-1).
//
// Numbers are written with %.17g, which reads back as the same double: displacements are tiny
// differences of positions (dL/L ~ 1e-4 and below) and post-processing divides them, so no
// digit is dropped. Each row is flushed; after the first row, writing one allocates nothing.

#include "DiscreteShape.hpp"
#include "TensionTest.hpp"

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/EquivalentCylinder.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Plugins/PlugInSupport.hpp"
#include "GranOO/Plugins/TableFile.hpp"
#include "GranOO/Util/StringDistance.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <set>

namespace Plugins {
namespace {

const std::vector<Util::AttributeSpec> attributeSpecs = {
    {"File", "string", "Sensors.txt", "", "output file name, in OutDir"},
};

enum class Kind {
  MeanDisplacement,
  MeanRotation,
  TotalForce,
  TotalTorque,
  Energy,
  BrokenBonds,
  EquivalentLength,
  EquivalentRadius,
  ElasticProperties,
  MeanPosition,
  SetSize,
  ContactForce,
  LargestStressRatio
};

// Elements: read once at Init (not empty); LiveElements: read at every row (the set may
// change, be empty or not exist yet: a Wear or AbradedSurface set that a detection fills).
enum class SetUse { Elements, LiveElements, Bonds, None };

struct KindInfo {
  const char* name;
  Kind kind;
  SetUse set;
  const char* defaultId; // nullptr: the Set
  std::vector<std::pair<const char*, const char*>> columns; // quantity, unit
};

const std::vector<KindInfo>& Kinds() {
  static const std::vector<KindInfo> kinds = {
      {"MeanDisplacement", Kind::MeanDisplacement, SetUse::Elements, nullptr,
       {{"DisplacementX", "m"}, {"DisplacementY", "m"}, {"DisplacementZ", "m"}}},
      {"MeanRotation", Kind::MeanRotation, SetUse::Elements, nullptr,
       {{"RotationX", "rad"}, {"RotationY", "rad"}, {"RotationZ", "rad"}}},
      {"TotalForce", Kind::TotalForce, SetUse::Elements, nullptr,
       {{"ForceX", "N"}, {"ForceY", "N"}, {"ForceZ", "N"}}},
      {"TotalTorque", Kind::TotalTorque, SetUse::Elements, nullptr,
       {{"TorqueX", "N.m"}, {"TorqueY", "N.m"}, {"TorqueZ", "N.m"}}},
      {"Energy", Kind::Energy, SetUse::None, "Energy",
       {{"Kinetic", "J"},
        {"Tension", "J"},
        {"Bending", "J"},
        {"Torsion", "J"},
        {"Spring", "J"},
        {"ExternalWork", "J"}}},
      {"BrokenBonds", Kind::BrokenBonds, SetUse::Bonds, nullptr, {{"BrokenBonds", "-"}}},
      {"EquivalentLength", Kind::EquivalentLength, SetUse::None, "Cylinder",
       {{"EquivalentLength", "m"}}},
      {"EquivalentRadius", Kind::EquivalentRadius, SetUse::None, "Cylinder",
       {{"EquivalentRadius", "m"}}},
      {"ElasticProperties", Kind::ElasticProperties, SetUse::None, "Tension",
       {{"YoungModulus", "Pa"}, {"PoissonRatio", "-"}}},
      {"MeanPosition", Kind::MeanPosition, SetUse::LiveElements, nullptr,
       {{"PositionX", "m"}, {"PositionY", "m"}, {"PositionZ", "m"}}},
      {"SetSize", Kind::SetSize, SetUse::LiveElements, nullptr, {{"Elements", "-"}}},
      {"ContactForce", Kind::ContactForce, SetUse::LiveElements, nullptr,
       {{"NormalForce", "N"}, {"LargestNormalForce", "N"}, {"Contacts", "-"}}},
      {"LargestStressRatio", Kind::LargestStressRatio, SetUse::None, "Bonds",
       {{"LargestStressRatio", "-"}}},
  };
  return kinds;
}

struct Sensor {
  const KindInfo* info = nullptr;
  std::string id, setId;
  Util::SourceLocation where;
  std::vector<std::uint32_t> items; // element or bond indices; empty with allBonds
  bool allBonds = false;
  std::string loadId;                // ElasticProperties: the <Load> (empty: the first)
  std::optional<TensionTest> tension; // ElasticProperties, from Init
};

class WriteSensors final : public DEM::PlugIn {
public:
  void ReadXml(const Util::XmlElement& element) override {
    fileName_ = ReadString(element, attributeSpecs, "File");
    Require(!fileName_.empty(), element, "File", "the sensor file name is empty",
            "write e.g. File=\"Sensors.txt\"");
    element.CheckChildren({"Sensor"});
    std::vector<std::string> kindNames;
    for (const KindInfo& k : Kinds()) kindNames.push_back(k.name);
    std::set<std::string> columnNames{"Iteration[-]", "Time[s]"};
    header_ = "Iteration[-]\tTime[s]";
    columns_ = 0;
    for (const Util::XmlElement& child : element.Children("Sensor")) {
      child.CheckAttributes({"Type", "Set", "Id", "Load"});
      Sensor sensor;
      const std::string type = child.Get<std::string>("Type");
      for (const KindInfo& k : Kinds())
        if (type == k.name) sensor.info = &k;
      if (!sensor.info) {
        const std::string guess = Util::StringDistance::DidYouMean(
            Util::StringDistance::ClosestNames(type, kindNames));
        throw Util::Error("unknown sensor type '" + type + "'", child.Where("Type"),
                          (guess.empty() ? std::string() : guess + " ") +
                              "the types are " + Util::StringDistance::QuotedList(kindNames));
      }
      const SetUse use = sensor.info->set;
      if ((use == SetUse::Elements || use == SetUse::LiveElements) && !child.Has("Set"))
        throw Util::Error("a " + type + " sensor needs the element set it measures",
                          child.Where("Set"), "add Set=\"xMax\" (an element set of the sample)");
      if (use == SetUse::None && child.Has("Set"))
        throw Util::Error("a " + type + " sensor measures the whole sample and takes no Set",
                          child.Where("Set"), "remove Set");
      sensor.setId = child.Get<std::string>("Set", std::string(DEM::DiscreteDomain::GlobalSetId));
      const char* defaultId = sensor.info->defaultId;
      sensor.id = child.Get<std::string>("Id", defaultId ? std::string(defaultId) : sensor.setId);
      Require(!sensor.id.empty(), child, "Id", "the sensor Id is empty",
              "Id prefixes the column names");
      if (child.Has("Load") && sensor.info->kind != Kind::ElasticProperties)
        throw Util::Error("only an ElasticProperties sensor takes a Load", child.Where("Load"),
                          "remove Load");
      sensor.loadId = child.Get<std::string>("Load", std::string());
      sensor.where = child.Where();
      for (const auto& [quantity, unit] : sensor.info->columns) {
        const std::string column = sensor.id + "_" + quantity + "[" + unit + "]";
        if (!columnNames.insert(column).second)
          throw Util::Error("a second column '" + column + "'", child.Where(),
                            "give this sensor another Id");
        header_ += "\t" + column;
        ++columns_;
      }
      sensors_.push_back(std::move(sensor));
    }
    if (sensors_.empty())
      throw Util::Error("WriteSensors has no <Sensor>", element.Where(),
                        "add e.g. <Sensor Type=\"MeanDisplacement\" Set=\"xMax\"/> inside it");
  }

  void Init(DEM::ComputeProblem& problem) override {
    FindItems(problem);
    file_.Create(problem.OutputPath(fileName_), header_ + '\n');
    row_.reserve(32 * (2 + header_.size() / 8));
  }

  void SaveState(DEM::StateRecord& state) const override { file_.SaveSize(state, "file"); }

  void Restore(DEM::ComputeProblem& problem, const DEM::StateRecord& state) override {
    FindItems(problem);
    file_.Reopen(problem.OutputPath(fileName_), state, "file");
    row_.reserve(32 * (2 + header_.size() / 8));
  }

  // A row: Iteration, Time and the columns, 25 characters each at most (%.17g and a tab).
  double OutputBytesPerRun(const DEM::ComputeProblem&) const override {
    return 25. * static_cast<double>(columns_ + 2);
  }

  void Run(DEM::ComputeProblem& problem) override {
    DEM::DiscreteDomain& domain = problem.Domain();
    row_.clear();
    Append(static_cast<double>(domain.iteration), true);
    Append(domain.time);
    for (const Sensor& sensor : sensors_) Measure(problem, domain, sensor);
    row_ += '\n';
    file_.Write(row_);
    file_.Flush();
  }

  void ElementsRemoved(DEM::ComputeProblem& problem) override {
    const DEM::DiscreteDomain& domain = problem.Domain();
    for (Sensor& sensor : sensors_) {
      if (sensor.tension)
        throw CannotFollowRemoval("WriteSensors", "an ElasticProperties sensor keeps its faces");
      if (sensor.info->set == SetUse::Elements)
        KeepRenumbered(sensor.items, domain.LastElementRenumbering());
      if (sensor.info->set == SetUse::Bonds && !sensor.allBonds)
        KeepRenumbered(sensor.items, domain.LastBondRenumbering());
    }
    if (fallbackShape_) {
      xMin_ = domain.GetElementSet("xMin");
      xMax_ = domain.GetElementSet("xMax");
      radius_ = domain.GetElementSet("radius");
    }
  }

private:
  // The elements and bonds each sensor reads, from the domain's sets.
  void FindItems(DEM::ComputeProblem& problem) {
    const DEM::DiscreteDomain& domain = problem.Domain();
    bool shaped = false;
    for (Sensor& sensor : sensors_) {
      try {
        if (sensor.info->set == SetUse::Elements) {
          sensor.items = domain.GetElementSet(sensor.setId).Items();
          if (sensor.items.empty())
            throw Util::Error("the element set '" + sensor.setId + "' is empty", {},
                              "a sensor needs at least one element");
        } else if (sensor.info->kind == Kind::ElasticProperties) {
          sensor.tension.emplace(problem, sensor.loadId, std::string(), TensionTest::Faces{});
        } else if (sensor.info->set == SetUse::Bonds) {
          sensor.allBonds = sensor.setId == DEM::DiscreteDomain::GlobalSetId;
          if (!sensor.allBonds) sensor.items = domain.GetBondSet(sensor.setId).Items();
        }
      } catch (const Util::Error& error) {
        throw Util::Error(error.Message(), sensor.where, error.Hint());
      }
      shaped = shaped || sensor.info->kind == Kind::EquivalentLength ||
               sensor.info->kind == Kind::EquivalentRadius;
    }
    if (shaped) {
      fallbackShape_ = true;
      for (const char* id : {"xMin", "xMax", "radius"})
        fallbackShape_ = fallbackShape_ && domain.HasElementSet(id) &&
                         !domain.GetElementSet(id).Empty();
      if (fallbackShape_) {
        xMin_ = domain.GetElementSet("xMin");
        xMax_ = domain.GetElementSet("xMax");
        radius_ = domain.GetElementSet("radius");
      }
    }
  }

  void Append(double value, bool first = false) {
    char text[32];
    const int n = std::snprintf(text, sizeof text, "%.17g", value);
    if (!first) row_ += '\t';
    row_.append(text, static_cast<std::size_t>(n));
  }
  void Append(const Eigen::Vector3d& v) {
    Append(v.x());
    Append(v.y());
    Append(v.z());
  }

  void Measure(DEM::ComputeProblem& problem, DEM::DiscreteDomain& domain,
               const Sensor& sensor) {
    const DEM::ElementArrays& e = domain.Elements();
    const double count = static_cast<double>(sensor.items.size());
    switch (sensor.info->kind) {
    case Kind::MeanDisplacement: {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t i : sensor.items) sum += e.position.Get(i) - e.initialPosition.Get(i);
      Append(sum / count);
      return;
    }
    case Kind::MeanRotation: {
      // Mean of the unit quaternions q q0^-1 taken in one hemisphere, renormalised: exact for
      // a rigid rotation of the set, and the usual chordal mean otherwise.
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      Eigen::Vector4d first = Eigen::Vector4d::Zero();
      for (std::uint32_t i : sensor.items) {
        Eigen::Vector4d c =
            (e.orientation.Get(i) * e.initialOrientation.Get(i).conjugate()).coeffs();
        if (i == sensor.items.front()) first = c;
        if (c.dot(first) < 0.) c = -c;
        sum += c;
      }
      Append(RotationVector(Eigen::Quaterniond(sum(3), sum(0), sum(1), sum(2))));
      return;
    }
    case Kind::TotalForce: {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t i : sensor.items) sum += e.force.Get(i);
      Append(sum);
      return;
    }
    case Kind::TotalTorque: {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (std::uint32_t i : sensor.items) centroid += e.position.Get(i);
      centroid /= count;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t i : sensor.items)
        sum += e.torque.Get(i) + (e.position.Get(i) - centroid).cross(e.force.Get(i));
      Append(sum);
      return;
    }
    case Kind::Energy: {
      const DEM::EnergyAccount& a = domain.energy;
      for (double value : {a.Kinetic(), a.tension, a.bending, a.torsion, a.spring, a.externalWork})
        Append(value);
      return;
    }
    case Kind::BrokenBonds: {
      std::size_t broken = 0;
      if (sensor.allBonds) {
        broken = domain.BrokenBondCount();
      } else {
        const std::vector<std::uint8_t>& flags = domain.Bonds().broken;
        for (std::uint32_t b : sensor.items) broken += flags[b];
      }
      Append(static_cast<double>(broken));
      return;
    }
    case Kind::ElasticProperties: { // E_M(t), nu_M(t) as in the thesis's Fig 3.12
      const DEM::TensionElasticity t = sensor.tension->Measure(problem, domain);
      Append(t.youngModulus);
      Append(t.poissonRatio);
      return;
    }
    case Kind::MeanPosition: {
      const std::vector<std::uint32_t>& items = LiveItems(domain, sensor.setId);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t i : items) sum += e.position.Get(i);
      Append(items.empty() ? Eigen::Vector3d::Constant(std::nan("")).eval()
                           : Eigen::Vector3d(sum / static_cast<double>(items.size())));
      return;
    }
    case Kind::SetSize:
      Append(static_cast<double>(LiveItems(domain, sensor.setId).size()));
      return;
    case Kind::ContactForce: {
      const std::vector<std::uint32_t>& items = LiveItems(domain, sensor.setId);
      member_.assign(e.Size(), 0);
      for (std::uint32_t i : items) member_[i] = 1;
      const DEM::ContactArrays& c = domain.Contacts();
      double total = 0., largest = 0., count = 0.;
      for (std::size_t k = 0; k < c.Size(); ++k) {
        if (!member_[c.first[k]] && !member_[c.second[k]]) continue;
        total += c.normalForce[k];
        largest = std::max(largest, c.normalForce[k]);
        count += 1.;
      }
      Append(total);
      Append(largest);
      Append(count);
      return;
    }
    case Kind::LargestStressRatio: {
      const DEM::BondArrays& b = domain.Bonds();
      double largest = 0.;
      for (std::size_t k = 0; k < b.Size(); ++k)
        if (!b.broken[k]) largest = std::max(largest, b.stressRatio[k]);
      Append(largest);
      return;
    }
    case Kind::EquivalentLength:
    case Kind::EquivalentRadius: {
      const DEM::EquivalentCylinder* cylinder = Cylinder(problem, domain);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      Append(!cylinder ? nan
                       : sensor.info->kind == Kind::EquivalentLength ? cylinder->length
                                                                     : cylinder->radius);
      return;
    }
    }
  }

  // The current members of a set read at every row: none while the set does not exist.
  const std::vector<std::uint32_t>& LiveItems(const DEM::DiscreteDomain& domain,
                                              const std::string& id) {
    if (id == DEM::DiscreteDomain::GlobalSetId) {
      all_.resize(domain.ElementCount());
      for (std::uint32_t i = 0; i < all_.size(); ++i) all_[i] = i;
      return all_;
    }
    const auto it = domain.ElementSets().find(id);
    static const std::vector<std::uint32_t> none;
    return it == domain.ElementSets().end() ? none : it->second.Items();
  }

  // The cylinder of the last UpdateDiscreteShape, else one computed now from the default face
  // sets (at most once per row), else nothing.
  const DEM::EquivalentCylinder* Cylinder(DEM::ComputeProblem& problem,
                                          const DEM::DiscreteDomain& domain) {
    const DiscreteShape& shape = problem.Service<DiscreteShape>();
    if (shape.valid) return &shape.cylinder;
    if (!fallbackShape_) return nullptr;
    if (fallbackIteration_ != domain.iteration) {
      fallback_ = DEM::EquivalentCylinder::Compute(domain, xMin_, xMax_, radius_, false);
      fallbackIteration_ = domain.iteration;
    }
    return &fallback_;
  }

  std::string fileName_, header_, row_;
  std::size_t columns_ = 0; // the sensors' columns, Iteration and Time aside
  std::vector<std::uint32_t> all_;     // LiveItems of Global
  std::vector<std::uint8_t> member_;   // ContactForce: per element, in the set
  std::vector<Sensor> sensors_;
  TableFile file_;
  bool fallbackShape_ = false;
  DEM::ElementSet xMin_, xMax_, radius_;
  DEM::EquivalentCylinder fallback_;
  std::int64_t fallbackIteration_ = -1;
};

} // namespace

GRANOO_REGISTER_PLUGIN(WriteSensors, "WriteSensors", ({"WriteSensors3D"}),
                       "Writes the <Sensor> columns (displacements, rotations, forces, torques, "
                       "energies, broken bonds, equivalent cylinder, E_M and nu_M of a tension test) to "
                       "OutDir/Sensors.txt",
                       (attributeSpecs))

} // namespace Plugins
