#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/register/RegionalSiftAligner.h"
#include "core/register/RigidFit.h"
#include "core/register/RoiCost.h"
#include "tests/core/register/TexturedTissue.h"

using namespace wsi;
using wsi::test::texturedImage;

namespace {

cv::Mat warp(const cv::Mat& img, const Transform& t) {
  cv::Mat out;
  cv::warpAffine(img, out, toCvAffine(t), img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(255));
  return out;
}

double centreError(const Transform& est, const Transform& truth, cv::Size size) {
  const cv::Point2d c(size.width / 2.0, size.height / 2.0);
  return cv::norm(apply(est, c) - apply(truth, c));
}

}  // namespace

TEST(RigidFit, RecoversExactRigidAndRejectsDegenerate) {
  const Transform t = rigid(0.7, 12, -30);
  std::vector<cv::Point2d> a = {{0, 0}, {100, 10}, {30, 80}}, b;
  for (const auto& p : a) b.push_back(apply(t, p));
  const auto fit = fitRigid(a, b);
  ASSERT_TRUE(fit.has_value());
  EXPECT_TRUE(fit->isApprox(t, 1e-9));
  EXPECT_FALSE(fitRigid({{0, 0}, {0, 0}, {0, 0}}, {{1, 1}, {1, 1}, {1, 1}}).has_value());
  EXPECT_FALSE(fitRigid({{0, 0}, {10, 10}, {20, 20}}, {{1, 1}, {11, 11}, {21, 21}}).has_value());
  EXPECT_EQ(allTriples(8).size(), 56u);
}

// The 56-proposal selection picks the right transform when a third of the matches are wrong.
TEST(Regional, SelectionPicksTrueProposalWithAThirdOfMatchesWrong) {
  const cv::Mat fixed = texturedImage({300, 300}, 3);
  const Transform truth = rigidAbout(0.05, 150, 150, 6, -4);  // moving -> fixed
  const cv::Mat moving = warp(fixed, truth.inverse());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(20, 280);
  std::vector<cv::Point2d> mov, fix;
  for (int i = 0; i < 8; ++i) {
    const cv::Point2d m(u(rng), u(rng));
    mov.push_back(m);
    fix.push_back(i % 3 == 2 ? cv::Point2d(u(rng), u(rng)) : apply(truth, m));  // 3 of 8 wrong-ish
  }
  std::vector<Transform> proposals;
  for (const auto& t : allTriples(8)) {
    std::vector<cv::Point2d> a, b;
    for (int i : t) a.push_back(mov[i]), b.push_back(fix[i]);
    if (auto f = fitRigid(a, b)) proposals.push_back(*f);
  }
  cv::Mat fg, mg;
  cv::cvtColor(fixed, fg, cv::COLOR_RGB2GRAY);
  cv::cvtColor(moving, mg, cv::COLOR_RGB2GRAY);
  RegionalParams p;
  const Selection s = RoiCost(fg, mg, p).select(proposals, Progress::none());
  ASSERT_GE(s.index, 0);
  EXPECT_LT(centreError(proposals[s.index], truth, fixed.size()), 0.5);
}

TEST(Regional, LevelRecoversKnownRigidMotion) {
  const cv::Mat fixed = texturedImage({400, 400}, 7);
  for (const Transform& truth : {rigidAbout(0.12, 200, 200, 9, -13), rigidAbout(-0.2, 200, 200, -15, 4)}) {
    const cv::Mat moving = warp(fixed, truth.inverse());
    const LevelResult r = alignRoiLevel(fixed, moving, RegionalParams{}, Progress::none());
    EXPECT_EQ(r.status, StageStatus::Ok) << r.message;
    EXPECT_EQ(r.matches, 8);
    EXPECT_LT(centreError(r.estimate, truth, fixed.size()), 1.0);
    EXPECT_NEAR(rotationAngle(r.estimate), rotationAngle(truth), 0.01);
    EXPECT_LE(r.costAfter, r.costBefore);
  }
}

TEST(Regional, BlankRoiGivesFewMatchesStatusNotCrash) {
  const cv::Mat blank(200, 200, CV_8UC3, cv::Scalar::all(255));
  const LevelResult r = alignRoiLevel(blank, blank, RegionalParams{}, Progress::none());
  EXPECT_EQ(r.status, StageStatus::Fallback);
  EXPECT_LT(r.matches, 3);
  EXPECT_TRUE(r.estimate.isApprox(Transform::Identity()));
}

TEST(Regional, RoiAtLevelKeepsPixelSizeAndClips) {
  const cv::Rect roi0(1000, 1000, 200, 100);
  const cv::Rect2d r2 = roiAtLevel(roi0, 2, {4000, 4000});
  EXPECT_DOUBLE_EQ(r2.width, 800);  // 200 px at level 2 = 800 level-0 px
  EXPECT_DOUBLE_EQ(r2.height, 400);
  EXPECT_DOUBLE_EQ(r2.x + r2.width / 2, 1100);
  const cv::Rect2d r3 = roiAtLevel(roi0, 3, {1500, 1500});  // 1600 x 800 around (1100, 1050), clipped
  EXPECT_DOUBLE_EQ(r3.x, 300);
  EXPECT_DOUBLE_EQ(r3.x + r3.width, 1500);
  EXPECT_DOUBLE_EQ(r3.y, 650);
  EXPECT_EQ(roiBaseLevel(roi0, 1024), 0);
  EXPECT_EQ(roiBaseLevel(cv::Rect(0, 0, 3000, 900), 1024), 2);  // 3000 / 4 <= 1024 < 3000 / 2
}

TEST(Regional, ParamsJsonRoundTripAndValidation) {
  RegionalParams p;
  p.spatialWeight = 2.5;
  p.fit = FitModel::Similarity;
  const RegionalParams q = paramsFromJson<RegionalParams>(Json(p), "p.json");
  EXPECT_EQ(q.spatialWeight, 2.5);
  EXPECT_EQ(q.fit, FitModel::Similarity);
  EXPECT_EQ(paramsFromJson<RegionalParams>(Json::parse("{}"), "p.json").levels, 4);  // defaults kept
  try {
    paramsFromJson<RegionalParams>(Json::parse(R"({"levels": 0, "cost": "magic"})"), "p.json");
    FAIL();
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("p.json"), std::string::npos);
    EXPECT_NE(m.find("levels: must be in [1, 8], got 0"), std::string::npos);
    EXPECT_NE(m.find("cost: must be one of"), std::string::npos);
  }
  EXPECT_THROW(paramsFromJson<RegionalParams>(Json::parse(R"({"levels": "four"})"), "p.json"), UsageError);
}

// The one-pass tissue-zssd equals its definition: the mean squared difference of the z-scored
// luminances over the pixels that are tissue in both images.
TEST(Regional, TissueZssdCostMatchesItsDefinition) {
  cv::Mat fixed, moving;
  cv::cvtColor(texturedImage({300, 300}, 11), fixed, cv::COLOR_RGB2GRAY);
  cv::cvtColor(warp(texturedImage({300, 300}, 11), rigidAbout(0.03, 150, 150, 2, -1)), moving, cv::COLOR_RGB2GRAY);
  RegionalParams p;
  p.cost = RegionalCost::TissueZssd;
  p.distancePenalty = 0;
  const RoiCost cost(fixed, moving, p);
  cv::Mat a, b;
  fixed.convertTo(a, CV_64F);
  moving.convertTo(b, CV_64F);
  const cv::Mat valid = (a < p.tissueThreshold) & (b < p.tissueThreshold);
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa, valid);
  cv::meanStdDev(b, mb, sb, valid);
  cv::Mat d = (a - ma[0]) / sa[0] - (b - mb[0]) / sb[0];
  d.setTo(0, ~valid);
  const double expected = d.dot(d) / cv::countNonZero(valid);
  EXPECT_GT(expected, 0.05);
  EXPECT_NEAR(cost.evaluate(Transform::Identity()), expected, 1e-6 * expected);
}

namespace {
LevelResult levelWith(int level, StageStatus status, LevelIssue issue, double agreement) {
  LevelResult l;
  l.level = level, l.status = status, l.issue = issue, l.agreement = agreement;
  return l;
}
}  // namespace

// The scanner pairs of the real-data benchmark: level 3 of a 512 px box found 1 match, levels 2-0
// matched with 95-100 % of the proposals agreeing and the result was right to 0.2 px — yet the pair
// was flagged. A coarse miss is forgiven only when the finer levels agree.
TEST(Regional, ACoarseLevelWithTooFewMatchesIsForgivenOnlyWhenTheFinerLevelsAgree) {
  const auto few = [](int r) { return levelWith(r, StageStatus::Fallback, LevelIssue::FewMatches, 0); };
  const auto ok = [](int r, double a) { return levelWith(r, StageStatus::Ok, LevelIssue::None, a); };
  std::vector<LevelResult> agreeing{few(3), ok(2, 1.0), ok(1, 0.95), ok(0, 1.0)};
  EXPECT_TRUE(confirmCoarseMisses(agreeing, {0}));
  EXPECT_EQ(agreeing[0].status, StageStatus::Skipped);
  EXPECT_NE(agreeing[0].message.find("confirm"), std::string::npos);
  // A frame-filling crop whose regional result was worse than the whole-tissue one: weak agreement.
  std::vector<LevelResult> weak{few(3), ok(2, 0.29), ok(1, 0.47), ok(0, 0.13)};
  EXPECT_FALSE(confirmCoarseMisses(weak, {0}));
  EXPECT_EQ(weak[0].status, StageStatus::Fallback);
  // The base level failing too, or nothing finer having run, is never a confirmation.
  std::vector<LevelResult> baseFails{few(3), few(2), ok(1, 1.0), few(0)};
  EXPECT_FALSE(confirmCoarseMisses(baseFails, {0, 1}));
  std::vector<LevelResult> alone{few(1)};
  EXPECT_FALSE(confirmCoarseMisses(alone, {0}));
  std::vector<LevelResult> twoMisses{few(3), few(2), ok(1, 0.9), ok(0, 0.8)};
  EXPECT_TRUE(confirmCoarseMisses(twoMisses, {0, 1}));
  std::vector<LevelResult> none{ok(1, 0.1)};
  EXPECT_TRUE(confirmCoarseMisses(none, {}));
}

// A box smaller than the minimum context grows about its centre, stays inside the slice and
// still holds the box; a large enough box, or minSide 0, is left as drawn.
TEST(Regional, ContextBoxGrowsSmallBoxesAboutTheirCentre) {
  const cv::Size bounds(2000, 1500);
  EXPECT_EQ(contextBox({500, 500, 100, 100}, 256, bounds), cv::Rect(422, 422, 256, 256));
  EXPECT_EQ(contextBox({500, 500, 300, 100}, 256, bounds), cv::Rect(500, 422, 300, 256));
  EXPECT_EQ(contextBox({10, 1400, 100, 100}, 256, bounds), cv::Rect(0, 1322, 188, 178));  // clipped at the edges
  EXPECT_EQ(contextBox({500, 500, 400, 400}, 256, bounds), cv::Rect(500, 500, 400, 400));
  EXPECT_EQ(contextBox({500, 500, 100, 100}, 0, bounds), cv::Rect(500, 500, 100, 100));
}
