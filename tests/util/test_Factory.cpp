#include "GranOO/Util/Factory.hpp"
#include "GranOO/Util/FactoryRegistration.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using Util::AttributeSpec;
using Util::Error;

namespace {

// A stand-in plugin hierarchy.
struct TestPlugIn {
  virtual ~TestPlugIn() = default;
  virtual std::string Kind() const = 0;
};

struct ApplyLoad : TestPlugIn {
  std::string Kind() const override { return "ApplyLoad"; }
};
struct ApplyBondLoad : TestPlugIn {
  std::string Kind() const override { return "ApplyBondLoad"; }
};
struct ResetLoad : TestPlugIn {
  std::string Kind() const override { return "ResetLoad"; }
};

using TestFactory = Util::Factory<TestPlugIn>;

TestFactory::Entry MakeEntry(std::string name, std::vector<std::string> aliases,
                             TestFactory::Creator creator) {
  return {std::move(name), std::move(aliases), "a test plugin", {}, std::move(creator)};
}

// A local table filled in an order different from the sorted one.
void Fill(TestFactory& factory) {
  factory.Register(MakeEntry("ResetLoad", {}, TestFactory::CreatorOf<ResetLoad>()));
  factory.Register(MakeEntry("ApplyLoad", {"ApplyLoad3D"}, TestFactory::CreatorOf<ApplyLoad>()));
  factory.Register(MakeEntry("ApplyBondLoad", {"ApplyBondLoad3D", "BondLoad"},
                             TestFactory::CreatorOf<ApplyBondLoad>()));
}

Error Caught(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "no Util::Error was thrown";
  return Error("nothing thrown");
}

// A separate base for the singleton, registered by a static object as a plugin's .cpp would.
struct StaticPlugIn {
  virtual ~StaticPlugIn() = default;
};
struct Gravity : StaticPlugIn {};

const Util::FactoryRegistration<StaticPlugIn> gravityRegistration(
    {"Gravity",
     {"Weight"},
     "Applies the weight of every discrete element",
     {{"G", "double", std::string("9.81"), "m/s^2", "gravitational acceleration"},
      {"Direction", "string", std::nullopt, "", "axis"}},
     Util::Factory<StaticPlugIn>::CreatorOf<Gravity>()});

} // namespace

TEST(Factory, CreatesByNameAndByAlias) {
  TestFactory factory;
  Fill(factory);
  EXPECT_EQ(factory.Create("ApplyLoad")->Kind(), "ApplyLoad");
  EXPECT_EQ(factory.Create("ApplyLoad3D")->Kind(), "ApplyLoad");
  EXPECT_EQ(factory.Create("BondLoad")->Kind(), "ApplyBondLoad");
  EXPECT_TRUE(factory.Has("ApplyBondLoad3D"));
  EXPECT_EQ(factory.Find("ApplyBondLoad3D")->name, "ApplyBondLoad");
  EXPECT_EQ(factory.Find("Nothing"), nullptr);
  EXPECT_EQ(factory.Find("applyload"), nullptr); // lookups are exact
}

TEST(Factory, UnknownNameSuggestsTheClosest) {
  TestFactory factory;
  Fill(factory);
  factory.SetKindName("plugin");
  const Error error = Caught([&] { factory.Create("ApplyLoda"); });
  EXPECT_EQ(error.Message(), "unknown plugin 'ApplyLoda'");
  // ApplyLoad is at distance 2, the closest; it must come first.
  EXPECT_EQ(error.Hint().rfind("did you mean 'ApplyLoad'", 0), 0u) << error.Hint();
}

TEST(Factory, UnknownNameErrorCarriesTheGivenLocation) {
  TestFactory factory;
  Fill(factory);
  Util::SourceLocation where;
  where.file = "run.inp";
  where.line = 12;
  where.element = "PlugIn";
  where.attribute = "Id";
  const Error error = Caught([&] { factory.Create("ResteLoad", where); });
  EXPECT_EQ(error.Where().line, 12);
  EXPECT_EQ(error.Where().attribute, "Id");
  EXPECT_NE(std::string(error.what()).find("run.inp:12"), std::string::npos) << error.what();
  EXPECT_NE(error.Hint().find("'ResetLoad'"), std::string::npos) << error.Hint();
}

TEST(Factory, EntriesAreSortedByName) {
  TestFactory factory;
  Fill(factory);
  std::vector<std::string> names;
  for (const TestFactory::Entry* entry : factory.Entries())
    names.push_back(entry->name);
  EXPECT_EQ(names, (std::vector<std::string>{"ApplyBondLoad", "ApplyLoad", "ResetLoad"}));
}

TEST(Factory, DuplicateNamesAndAliasesAreErrorsThatRegisterNothing) {
  TestFactory factory;
  Fill(factory);
  EXPECT_THROW(factory.Register(MakeEntry("ApplyLoad", {}, TestFactory::CreatorOf<ApplyLoad>())),
               Error);
  // A new name whose alias is taken by another entry's alias.
  EXPECT_THROW(
      factory.Register(MakeEntry("NewLoad", {"ApplyLoad3D"}, TestFactory::CreatorOf<ApplyLoad>())),
      Error);
  EXPECT_FALSE(factory.Has("NewLoad")); // nothing half-registered
  // A name equal to an existing alias.
  EXPECT_THROW(factory.Register(MakeEntry("BondLoad", {}, TestFactory::CreatorOf<ApplyLoad>())),
               Error);
  EXPECT_THROW(factory.Register(MakeEntry("", {}, TestFactory::CreatorOf<ApplyLoad>())), Error);
  EXPECT_THROW(factory.Register(MakeEntry("NoCreator", {}, nullptr)), Error);
  EXPECT_EQ(factory.Entries().size(), 3u);
}

TEST(Factory, DefaultKindNameIsTheReadableBaseType) {
  TestFactory factory;
  EXPECT_NE(factory.KindName().find("TestPlugIn"), std::string::npos) << factory.KindName();
  const Error error = Caught([&] { factory.Create("Anything"); });
  EXPECT_NE(error.Hint().find("none is registered"), std::string::npos) << error.Hint();
}

TEST(Factory, StaticRegistrationFillsTheSingleton) {
  auto& factory = Util::Factory<StaticPlugIn>::Instance();
  EXPECT_EQ(&factory, &Util::Factory<StaticPlugIn>::Instance());
  ASSERT_TRUE(factory.Has("Gravity"));
  EXPECT_NE(factory.Create("Weight"), nullptr);
  const auto& entry = factory.Get("Gravity");
  EXPECT_EQ(entry.doc, "Applies the weight of every discrete element");
  ASSERT_EQ(entry.attributes.size(), 2u);
  EXPECT_FALSE(entry.attributes[0].IsRequired());
  EXPECT_EQ(entry.attributes[0].unit, "m/s^2");
  EXPECT_TRUE(entry.attributes[1].IsRequired());
  EXPECT_EQ(AttributeSpec::Names(entry.attributes), (std::vector<std::string>{"G", "Direction"}));
}
