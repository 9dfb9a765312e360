// The rule that shares the SNs among gn.count GNs: contiguous runs of the patrol
// order, sizes differing by at most one, every SN served by exactly one GN.
#include "area/gn_partition.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

using namespace covernet::core;

TEST(GnPartition, OneGnServesEverySn) {
  const SnRun run = sns_served_by(0, 16, 1);
  EXPECT_EQ(run.first, 0);
  EXPECT_EQ(run.end, 16);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(gn_serving(i, 16, 1), 0);
}

TEST(GnPartition, EvenCountsGiveEqualContiguousRuns) {
  // 64 SNs, 4 GNs: 16 each, i.e. two rows of an 8 x 8 split per GN.
  for (int g = 0; g < 4; ++g) {
    const SnRun run = sns_served_by(g, 64, 4);
    EXPECT_EQ(run.first, 16 * g);
    EXPECT_EQ(run.size(), 16);
  }
  EXPECT_EQ(gn_serving(15, 64, 4), 0);
  EXPECT_EQ(gn_serving(16, 64, 4), 1);
  EXPECT_EQ(gn_serving(63, 64, 4), 3);
}

TEST(GnPartition, UnevenCountsGiveTheFirstGnsOneMore) {
  // 16 SNs, 3 GNs: 6, 5, 5.
  EXPECT_EQ(sns_served_by(0, 16, 3).size(), 6);
  EXPECT_EQ(sns_served_by(1, 16, 3).first, 6);
  EXPECT_EQ(sns_served_by(1, 16, 3).size(), 5);
  EXPECT_EQ(sns_served_by(2, 16, 3).first, 11);
  EXPECT_EQ(sns_served_by(2, 16, 3).end, 16);
}

TEST(GnPartition, EverySnHasExactlyTheGnWhoseRunHoldsIt) {
  for (int sns : {1, 4, 16, 64}) {
    for (int gns = 1; gns <= sns; ++gns) {
      std::vector<int> served(static_cast<std::size_t>(sns), 0);
      int next = 0;
      for (int g = 0; g < gns; ++g) {
        const SnRun run = sns_served_by(g, sns, gns);
        EXPECT_EQ(run.first, next) << sns << " SNs, " << gns << " GNs: runs are contiguous";
        EXPECT_GE(run.size(), sns / gns);
        EXPECT_LE(run.size(), sns / gns + 1);
        for (int i = run.first; i < run.end; ++i) {
          ++served[static_cast<std::size_t>(i)];
          EXPECT_EQ(gn_serving(i, sns, gns), g) << "SN " << i << " of " << sns << ", " << gns << " GNs";
        }
        next = run.end;
      }
      EXPECT_EQ(next, sns);
      for (int n : served) EXPECT_EQ(n, 1);
    }
  }
}

TEST(GnPartition, RejectsCountsOutsideOneToTheSns) {
  EXPECT_THROW(sns_served_by(0, 4, 0), std::invalid_argument);
  EXPECT_THROW(sns_served_by(0, 4, 5), std::invalid_argument);
  EXPECT_THROW(sns_served_by(2, 4, 2), std::invalid_argument);
  EXPECT_THROW(gn_serving(4, 4, 2), std::invalid_argument);
  EXPECT_THROW(gn_serving(-1, 4, 2), std::invalid_argument);
  EXPECT_THROW(gn_serving(0, 4, 0), std::invalid_argument);
}
