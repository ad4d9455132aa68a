#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/ResourceLimits.hpp"

#include <gtest/gtest.h>

#include <cmath>

using Util::ResourceLimits;

TEST(ResourceLimits, BytesInDecimalUnits) {
  EXPECT_EQ(ResourceLimits::Bytes(512.), "512 B");
  EXPECT_EQ(ResourceLimits::Bytes(8.5e15), "8.5 PB");
  EXPECT_EQ(ResourceLimits::Bytes(1.5e9), "1.5 GB");
  EXPECT_EQ(ResourceLimits::Bytes(820e3), "820 kB");
}

TEST(ResourceLimits, MemoryAndDiskAreReadFromTheSystem) {
  const double memory = ResourceLimits::AvailableMemory();
  EXPECT_GT(memory, 1e6); // a machine that runs the tests has more than a megabyte
  EXPECT_TRUE(std::isfinite(memory));
  const double disk = ResourceLimits::FreeDisk("/tmp");
  EXPECT_GT(disk, 0.);
  // A folder still to be created is judged by its nearest existing ancestor.
  EXPECT_NEAR(ResourceLimits::FreeDisk("/tmp/granoo-not-there/a/b") / disk, 1., 0.01);
}

TEST(ResourceLimits, RequireNamesTheNeedAndWhatIsThere) {
  EXPECT_NO_THROW(ResourceLimits::RequireMemory(1e3, "x", "y"));
  try {
    ResourceLimits::RequireMemory(1e30, "cooking it", "cook less");
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_NE(e.Message().find("cooking it would need about 1e+06 YB of memory"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.Hint(), "cook less");
  }
  EXPECT_THROW(ResourceLimits::RequireDisk(1e30, "/tmp", "it", "less"), Util::Error);
  EXPECT_NO_THROW(ResourceLimits::RequireDisk(1., "/tmp", "it", "less"));
}
