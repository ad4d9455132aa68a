// Cluster::Ranks: alone (CTest runs this program directly) and on two ranks (mpi.ranks runs
// it under `mpirun -np 2` with GRANOO_EXPECT_RANKS=2), the same assertions in both.
#include "GranOO/Cluster/Ranks.hpp"

#include "GranOO/Util/Error.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace {

// MPI is initialised once per process: one Ranks for every test, finalised at exit.
const Cluster::Ranks& World() {
  static int argc = 1;
  static char name[] = "test_Ranks";
  static char* arguments[] = {name, nullptr};
  static char** argv = arguments;
  static const Cluster::Ranks ranks(argc, argv);
  return ranks;
}

int ExpectedRanks() {
  const char* n = std::getenv("GRANOO_EXPECT_RANKS");
  return n ? std::atoi(n) : 1;
}

} // namespace

TEST(Ranks, AreThoseOfTheLaunch) {
  EXPECT_EQ(World().Size(), ExpectedRanks());
  EXPECT_GE(World().Rank(), 0);
  EXPECT_LT(World().Rank(), World().Size());
  EXPECT_EQ(World().Root(), World().Rank() == 0);
  EXPECT_GE(World().LocalSize(), 1);
  EXPECT_LE(World().LocalSize(), World().Size());
}

TEST(Ranks, DealItemsRoundRobin) {
  const Cluster::Ranks& w = World();
  std::string mine;
  for (std::size_t i = 0; i < 11; ++i) {
    EXPECT_EQ(w.Mine(i), static_cast<int>(i) % w.Size() == w.Rank()) << i;
    if (w.Mine(i)) mine += std::to_string(i) + ",";
  }
  // Every item is exactly one rank's.
  std::vector<int> owners(11, 0);
  for (const std::string& from : w.Exchange(mine))
    for (std::size_t at = 0; at < from.size();) {
      const std::size_t comma = from.find(',', at);
      ++owners.at(std::stoul(from.substr(at, comma - at)));
      at = comma + 1;
    }
  for (int count : owners) EXPECT_EQ(count, 1);
}

TEST(Ranks, ExchangeGivesEveryRankEveryTextInRankOrder) {
  const Cluster::Ranks& w = World();
  // Texts of different lengths, one empty, one with a zero byte.
  const auto textOf = [](int rank) {
    return rank == 0 ? std::string() : std::string(static_cast<std::size_t>(rank) * 1000, 'x') +
                                           std::string(1, '\0') + std::to_string(rank);
  };
  const std::vector<std::string> all = w.Exchange(textOf(w.Rank()));
  ASSERT_EQ(all.size(), static_cast<std::size_t>(w.Size()));
  for (int r = 0; r < w.Size(); ++r) EXPECT_EQ(all[static_cast<std::size_t>(r)], textOf(r));
}

TEST(Ranks, ShareGivesTheRootsText) {
  const Cluster::Ranks& w = World();
  EXPECT_EQ(w.Share(w.Root() ? "the root's" : "another's"), "the root's");
}

TEST(Ranks, PackAndUnpackRoundTrip) {
  const std::vector<std::string> fields = {"", "a:b", std::string("\0x", 2), "12:", "end"};
  EXPECT_EQ(Cluster::Ranks::Unpack(Cluster::Ranks::Pack(fields)), fields);
  EXPECT_TRUE(Cluster::Ranks::Unpack("").empty());
}

TEST(Ranks, UnpackRefusesMalformedMessages) {
  for (const char* bad : {"5:ab", "x:ab", "3ab", "2:ab1"})
    EXPECT_THROW(Cluster::Ranks::Unpack(bad), Util::Error) << bad;
}
