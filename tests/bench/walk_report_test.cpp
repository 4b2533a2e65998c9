// The bench's statistics (bench/walk_report.h, bench/median.h) on small hand-made walks: exact values.
#include <gtest/gtest.h>

#include "bench/median.h"
#include "bench/walk_report.h"

namespace seedwood::bench {
namespace {

/// A walk of the given frame times, every other per-frame figure zero, one tree.
WalkResult handMadeWalk(const std::vector<double>& frameMs) {
  WalkResult r;
  r.trees = 1;
  for (size_t k = 0; k < frameMs.size(); ++k) {
    r.frameMs.push_back(frameMs[k]);
    r.updateMs.push_back(0), r.lodMs.push_back(0), r.meshMs.push_back(frameMs[k]);
    for (auto* v : {&r.triangles, &r.vertices, &r.bytesPerSecond, &r.physical, &r.procedural, &r.fixed, &r.culledTrees,
                    &r.physicsSteps, &r.physicalBranchSteps, &r.uploadBytes, &r.meshUploadBytes, &r.paletteBytes,
                    &r.rebuiltTrees}) {
      v->push_back(0);
    }
    r.trianglesPerFrame.push_back(1000);
    r.memoryBytes.push_back(static_cast<double>(100 * (k + 1)));
    core::ForestBuildStats b;
    b.firstBuilds = k;
    r.builds.push_back(b);
  }
  return r;
}

TEST(BenchMedian, OddEvenAndEmpty) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({}), 0);
}

TEST(BenchWalkReport, StallsAreTheLaterFramesAgainstTheirMedian) {
  // Frame 0 (the first builds) is left out of the median; frame 3 is the stall.
  const Json j = walkReport(handMadeWalk({50, 2, 2, 8, 2, 4}));
  EXPECT_EQ(j["frameMs"].get<double>(), 3.0);  // median of all six
  const Json& st = j["stall"];
  EXPECT_EQ(st["firstFrameMs"].get<double>(), 50.0);
  EXPECT_EQ(st["maxMs"].get<double>(), 8.0);
  EXPECT_EQ(st["maxOverMedian"].get<double>(), 4.0);  // median of 2, 2, 8, 2, 4 is 2
  EXPECT_EQ(st["p99Ms"].get<double>(), 4.0);          // index floor(0.99 · 4) of the sorted later frames
  EXPECT_EQ(st["firstFrameTriangles"].get<size_t>(), 1000u);
  ASSERT_EQ(st["slowest"].size(), 5u);
  EXPECT_EQ(st["slowest"][0]["frame"].get<size_t>(), 3u);
  EXPECT_EQ(st["slowest"][0]["firstBuilds"].get<size_t>(), 3u);  // what frame 3 built
  EXPECT_EQ(st["slowest"][1]["frame"].get<size_t>(), 5u);
  EXPECT_EQ(j["builds"]["firstBuilds"].get<size_t>(), 0u + 1 + 2 + 3 + 4 + 5);
  EXPECT_EQ(j["memory"]["peakBytes"].get<double>(), 600.0);
}

TEST(BenchBudgetReport, SettlesFromTheFirstFrameAfterWhichEveryFrameIsWithinTenPercent) {
  WalkResult r = handMadeWalk(std::vector<double>(10, 1.0));
  r.trianglesPerFrame = {2000, 1500, 1050, 950, 1200, 1000, 1090, 1000, 920, 1000};
  const Json b = budgetReport(r, 1000);
  EXPECT_EQ(b["target"].get<size_t>(), 1000u);
  EXPECT_EQ(b["withinTenPercentFromFrame"].get<int>(), 5);  // frame 4 is 20 % over
  EXPECT_NEAR(b["maxDeviationAfterFrame5"].get<double>(), 0.09, 1e-12);
  r.trianglesPerFrame.back() = 1200;
  EXPECT_EQ(budgetReport(r, 1000)["withinTenPercentFromFrame"].get<int>(), -1);  // never settled
}

}  // namespace
}  // namespace seedwood::bench
