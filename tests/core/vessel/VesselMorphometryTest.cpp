// Morphometry on phantoms rendered from the generator's tube model: the centre line, radius,
// length and branch points against the model itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/vessel/CentrelineScore.h"
#include "core/vessel/CentrelineTree.h"
#include "core/vessel/DistanceField.h"
#include "core/vessel/LumenVolume.h"
#include "core/vessel/VesselMorphometry.h"
#include "tests/core/vessel/VesselPhantom.h"

namespace wsi {
namespace {

CentrelineScore analyseAndScore(const std::vector<synth::VesselTube>& tubes, const test::PhantomStack& s,
                                VesselAnalysis* out = nullptr, const char* name = "") {
  const RegisteredMasks masks = test::phantomMasks(tubes, s);
  const VesselAnalysis a = analyseVessel(masks, VesselAnalysisParams{}, Progress::none());
  EXPECT_EQ(a.status, StageStatus::Ok) << a.message;
  const TruthVesselModel truth = test::phantomTruth(tubes, s);
  const CentrelineScore sc = scoreCentreline(a, truth, 20);
  std::printf(
      "[ vessel ] %s: %zu branches, %zu branch points, centreline median %.2f um (p90 %.2f), radius error %.1f %%, "
      "trunk %.1f um vs %.1f um (%+.1f %%), tortuosity %.3f\n",
      name, a.branches.size(), a.branchPoints.size(), sc.medianDistance, sc.p90Distance, 100 * sc.medianRadiusError,
      sc.trunkLength, sc.trueLength, 100 * sc.lengthError, a.tortuosity);
  for (size_t k = 0; k < sc.branchPointDistances.size(); ++k)
    std::printf("[ vessel ] %s: true branch point %zu found within %.1f um\n", name, k + 1, sc.branchPointDistances[k]);
  if (std::getenv("WSI_VESSEL_DEBUG"))
    for (const auto& b : a.branches)
      std::printf("  branch %d parent %d %s->%s len %.1f r %.1f  (%.1f,%.1f,%.1f) -> (%.1f,%.1f,%.1f)\n", b.id,
                  b.parent, toString(b.startKind), toString(b.endKind), b.length, b.meanRadius,
                  b.points.front().position.x(), b.points.front().position.y(), b.points.front().position.z(),
                  b.points.back().position.x(), b.points.back().position.y(), b.points.back().position.z());
  if (out) *out = a;
  return sc;
}

TEST(VesselMorphometry, StraightTiltedTube) {
  test::PhantomStack s;
  const auto t = test::phantomTube(s, 40, 0.5);
  VesselAnalysis a;
  const CentrelineScore sc = analyseAndScore({t}, s, &a, "straight");
  EXPECT_EQ(a.branches.size(), 1u);
  EXPECT_TRUE(a.branchPoints.empty());
  EXPECT_LE(sc.medianDistance, 2.0);
  EXPECT_LE(sc.medianRadiusError, 0.05);
  EXPECT_LE(std::abs(sc.lengthError), 0.05);
  EXPECT_NEAR(a.tortuosity, 1.0, 0.01);
}

TEST(VesselMorphometry, CurvedTube) {
  test::PhantomStack s;
  s.sections = 40;
  s.box0 = {0, 0, 480, 400};
  const auto t = test::phantomTube(s, 30, 0.3, 60, 160);
  VesselAnalysis a;
  const CentrelineScore sc = analyseAndScore({t}, s, &a, "curved");
  EXPECT_TRUE(a.branchPoints.empty());
  EXPECT_LE(sc.medianDistance, 4.0);
  EXPECT_LE(sc.medianRadiusError, 0.10);
  EXPECT_LE(std::abs(sc.lengthError), 0.10);
  EXPECT_GT(a.tortuosity, 1.02);
}

TEST(VesselMorphometry, BranchPoint) {
  test::PhantomStack s;
  const std::vector<synth::VesselTube> tubes = test::branchingTubes(s);
  VesselAnalysis a;
  const CentrelineScore sc = analyseAndScore(tubes, s, &a, "branch");
  ASSERT_EQ(sc.branchPointDistances.size(), 1u);
  EXPECT_LE(sc.branchPointDistances[0], 20.0);
  EXPECT_EQ(sc.spuriousBranchPoints, 0);
  EXPECT_EQ(a.branches.size(), 3u);
  EXPECT_LE(sc.medianDistance, 4.0);
  EXPECT_LE(sc.medianRadiusError, 0.10);
}

TEST(VesselMorphometry, TheRootIsTheWidestOpeningNotTheLargest) {
  // A branch still joined to its parent at the last section: that opening (the pair, with a bulge)
  // has the larger area, but its centre lies between the two lumens. The root is the opening with
  // the widest lumen at its centre, the parent's first section, so the branch's path meets the
  // parent's where the branch shows (about 80 um in, where it has left the parent's lumen), not on
  // the last section, which rooting at the pair would give.
  test::PhantomStack s;
  const std::vector<synth::VesselTube> tubes = test::mergedBranchTubes(s);
  const RegisteredMasks masks = test::phantomMasks(tubes, s);
  const VesselAnalysisParams params;
  const LumenVolume vol = buildLumenVolume(masks, analysisUnits(masks, params), params.maxVoxels, Progress::none());
  const std::vector<float> dist = lumenDistance(vol);
  std::vector<TreeNode> openings = findOpenings(vol, dist);
  ASSERT_EQ(openings.size(), 2u);
  std::sort(openings.begin(), openings.end(), [](const TreeNode& a, const TreeNode& b) { return a.area < b.area; });
  EXPECT_NEAR(openings[1].position.z(), s.zOf(s.sections - 1), 1e-6);  // the pair's is the larger
  const VoxelTree tree = centrelineTree(vol, dist, params, Progress::none());
  ASSERT_GE(tree.source, 0);
  EXPECT_NEAR(tree.nodes[size_t(tree.source)].position.z(), 0.0, 1e-6);
  VesselAnalysis a;
  const CentrelineScore sc = analyseAndScore(tubes, s, &a, "joined branch");
  ASSERT_GE(a.branchPoints.size(), 1u);
  EXPECT_LE(a.branchPoints[0].z(), s.zOf(s.sections - 1) - 20.0);
  EXPECT_EQ(sc.branchPointDistances.size(), 1u);
}

}  // namespace
}  // namespace wsi
