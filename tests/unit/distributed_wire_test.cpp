// The byte encoding results cross MPI ranks in (src/distributed/wire.hpp) must give back every value
// exactly, bit patterns of doubles included, and refuse a message that is short or too long.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "distributed/ranks.hpp"
#include "distributed/wire.hpp"

namespace pedroute {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(DistributedWire, RoundTripKeepsEveryBit) {
  const std::vector<double> values{0.0, -0.0, 1.0 / 3.0, std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(), -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN(), 170.23456789012345};
  WireWriter w;
  w.f64s(values);
  w.i64s({-7, 0, 2147483647});
  w.u64(0xfedcba9876543210ull);
  WireReader r(w.bytes());
  const std::vector<double> back = r.f64s();
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(bits(back[i]), bits(values[i])) << i;
  EXPECT_EQ(r.i64s(), (std::vector<int>{-7, 0, 2147483647}));
  EXPECT_EQ(r.u64(), 0xfedcba9876543210ull);
  EXPECT_NO_THROW(r.expect_end());
}

TEST(DistributedWire, ShortOrLongMessagesAreRefused) {
  WireWriter w;
  w.f64(1.5);
  const std::string truncated = w.bytes().substr(0, 5);
  WireReader short_reader(truncated);
  EXPECT_THROW(short_reader.f64(), std::runtime_error);
  w.u64(1);
  WireReader long_reader(w.bytes());
  long_reader.f64();
  EXPECT_THROW(long_reader.expect_end(), std::runtime_error);
}

// Without mpirun the process is rank 0 of 1, owns every replication and exchanges nothing.
TEST(DistributedRanks, SingleProcessOwnsEverything) {
  const Ranks ranks = world_ranks();
  EXPECT_EQ(ranks.size, 1);
  EXPECT_TRUE(ranks.root());
  std::vector<int> results{3, 1, 4};
  share_results<int>(results, ranks, [](WireWriter& w, const int& v) { w.i64(v); },
                     [](WireReader& r) { return static_cast<int>(r.i64()); });
  EXPECT_EQ(results, (std::vector<int>{3, 1, 4}));
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(ranks.owns(i));
}

// The split by index covers every replication exactly once for any number of ranks.
TEST(DistributedRanks, IndexSplitIsAPartition) {
  for (int size = 1; size <= 7; ++size)
    for (int i = 0; i < 50; ++i) {
      int owners = 0;
      for (int rank = 0; rank < size; ++rank) owners += Ranks{rank, size}.owns(i);
      EXPECT_EQ(owners, 1) << "size " << size << " index " << i;
    }
}

}  // namespace
}  // namespace pedroute
