#include "GranOO/DEM/BondLaw.hpp"

#include "GranOO/DEM/Renumbering.hpp"

#include "GranOO/DEM/BondArrays.hpp"
#include "GranOO/DEM/BondLawTable.hpp"
#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/LawParameters.hpp"
#include "GranOO/DEM/PlugIn.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/Logger.hpp"
#include "GranOO/Util/StringConversion.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace DEM {

// ------------------------------------------------------------------------------- BondLaw

BondLaw::BondLaw(const std::vector<std::string>& columnNames) {
  for (const std::string& name : columnNames) columns_.push_back({name, {}});
}

void BondLaw::Resize(std::size_t bonds) {
  ++revision_;
  for (NamedColumn& c : columns_) c.values.resize(bonds, 0.);
}

void BondLaw::KeepIf(const std::vector<std::uint32_t>& newIndex) {
  ++revision_;
  for (NamedColumn& c : columns_) DEM::KeepIf(c.values, newIndex);
}

bool BondLaw::SameColumns(const BondLaw& other) const { return columns_ == other.columns_; }

double BondLaw::Derive(std::size_t column, const BondArrays&, std::uint32_t) const {
  throw std::logic_error("bond law column " + ColumnName(column) + " is not derived");
}

bool BondLaw::HoldsDerivation(std::size_t c, const BondArrays& bonds, std::uint8_t id) const {
  const std::vector<double>& values = columns_[c].values;
  for (std::uint32_t i = 0; i < bonds.Size(); ++i) {
    const double expected = bonds.law[i] == id ? Derive(c, bonds, i) : 0.;
    if (std::memcmp(&values[i], &expected, sizeof expected) != 0) return false;
  }
  return true;
}

void BondLaw::RestoreDerivation(std::size_t c, const BondArrays& bonds, std::uint8_t id) {
  std::vector<double>& values = Column(c);
  for (std::uint32_t i = 0; i < bonds.Size(); ++i)
    values[i] = bonds.law[i] == id ? Derive(c, bonds, i) : 0.;
}

// -------------------------------------------------------------------------- BondLawTable

BondLawTable::BondLawTable(const BondLawTable& other) : names_(other.names_) {
  for (const auto& law : other.laws_) laws_.push_back(law->Clone());
}

BondLawTable& BondLawTable::operator=(const BondLawTable& other) {
  if (this != &other) *this = BondLawTable(other);
  return *this;
}

const std::string& BondLawTable::Name(std::uint8_t id) const {
  static const std::string plain = PlainName;
  return id == Plain ? plain : names_.at(id - 1u);
}

std::uint8_t BondLawTable::Find(const std::string& name) const {
  if (name == PlainName) return Plain;
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? NotFound : static_cast<std::uint8_t>(it - names_.begin() + 1);
}

std::uint8_t BondLawTable::Require(const std::string& name, std::size_t bonds) {
  const std::uint8_t id = Find(name);
  if (id != NotFound) return id;
  if (Size() >= NotFound) throw Util::Error("too many bond laws in one domain (254 at most)");
  std::unique_ptr<BondLaw> law = BondLawFactory::Instance().Create(name);
  law->Resize(bonds);
  names_.push_back(BondLawFactory::Instance().Get(name).name);
  laws_.push_back(std::move(law));
  return static_cast<std::uint8_t>(names_.size());
}

BondLaw& BondLawTable::Get(std::uint8_t id) { return *laws_.at(id - 1u); }

const BondLaw& BondLawTable::Get(std::uint8_t id) const { return *laws_.at(id - 1u); }

void BondLawTable::Resize(std::size_t bonds) {
  for (auto& law : laws_) law->Resize(bonds);
}

void BondLawTable::KeepIf(const std::vector<std::uint32_t>& newIndex) {
  for (auto& law : laws_) law->KeepIf(newIndex);
}

bool BondLawTable::operator==(const BondLawTable& other) const {
  if (names_ != other.names_) return false;
  for (std::size_t i = 0; i < laws_.size(); ++i)
    if (!laws_[i]->SameColumns(*other.laws_[i])) return false;
  return true;
}

// ---------------------------------------------------------- the ConvertBondTo<Law> plugin

namespace {

const char* const SetAttribute = "Bond3DSet";

// Gives every bond of a set the law it was registered for, with the law's declared
// attributes as parameters.
class ConvertBondToLaw final : public PlugIn {
public:
  explicit ConvertBondToLaw(std::string law) : law_(std::move(law)) {}

  void ReadXml(const Util::XmlElement& element) override {
    const BondLawFactory::Entry& entry = BondLawFactory::Instance().Get(law_);
    setId_ = element.Get(SetAttribute, DiscreteDomain::GlobalSetId);
    const std::unique_ptr<BondLaw> law = entry.creator();
    parameters_ = ReadLawParameters(element, entry.attributes,
                                    [&](const std::vector<double>& p) { law->CheckParameters(p); });
    summary_ = DescribeLawParameters(entry.attributes, parameters_);
  }

  void Run(ComputeProblem& problem) override {
    DiscreteDomain& domain = problem.Domain();
    const BondSet bonds = domain.GetBondSet(setId_);
    for (std::uint32_t bond : bonds) domain.SetBondLaw(bond, law_, parameters_);
    if (bonds.Empty())
      Util::Log(Util::Logger::Level::Warning) << "ConvertBondTo" << law_ << ": bond set '"
                                              << setId_ << "' is empty, nothing converted";
    else if (!problem.Quiet())
      Util::Log(Util::Logger::Level::Info) << "ConvertBondTo" << law_ << ": " << bonds.Size()
                                           << " bonds of '" << setId_ << "' carry the " << law_
                                           << " law (" << summary_ << ")";
  }

private:
  std::string law_, setId_, summary_;
  std::vector<double> parameters_;
};

} // namespace

BondLawRegistration::BondLawRegistration(BondLawFactory::Entry law,
                                         std::vector<std::string> plugInAliases) {
  BondLawFactory::Instance().SetKindName("bond law");
  std::vector<Util::AttributeSpec> attributes = {
      {SetAttribute, "string", DiscreteDomain::GlobalSetId, "", "Id of the bond set to convert"}};
  attributes.insert(attributes.end(), law.attributes.begin(), law.attributes.end());
  for (const Util::AttributeSpec& spec : law.attributes)
    if (spec.type != "double" || (spec.defaultValue &&
                                  !Util::StringConversion::ToDouble(*spec.defaultValue)))
      throw Util::Error("bond law '" + law.name + "': attribute " + spec.name +
                        " must be a double with a numeric default");
  const std::string name = law.name;
  PlugInFactory::Instance().Register(
      {"ConvertBondTo" + name, std::move(plugInAliases),
       "Gives every bond of a set the bond law " + name + ": " + law.doc, std::move(attributes),
       [name] { return std::unique_ptr<PlugIn>(std::make_unique<ConvertBondToLaw>(name)); }});
  BondLawFactory::Instance().Register(std::move(law));
}

} // namespace DEM
