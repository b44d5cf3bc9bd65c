// core/metrics/Evaluation: a registration's pairs counted against the true rigid transforms', and
// the vessel's geometry (lumen centres, tilt).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Json.h"
#include "core/metrics/Evaluation.h"

namespace wsi {
namespace {

VariantScore withPairTre(std::vector<double> t) {
  VariantScore s;
  s.pairTre = std::move(t);
  return s;
}

// A large pair TRE that the truth shares is tissue deformed within the box, not a wrong pair; one
// well above the truth's is; pairs without a value on either side are not counted.
TEST(Evaluation, PairsWorseThanTheTrueRigidTransforms) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const VariantScore truth = withPairTre({3.0, 25.0, 1.0, nan, 2.0});
  const VariantScore ours = withPairTre({0.5, 24.0, 6.0, 9.0, 4.5});
  EXPECT_EQ(pairsWorseThanTruth(ours, truth, 2.0), 2);  // pairs 2 (6 vs 1) and 4 (4.5 vs 2)
  EXPECT_EQ(pairsWorseThanTruth(ours, truth, 3.0), 1);
  EXPECT_EQ(pairsWorseThanTruth(truth, truth, 0.0), 0);
  EXPECT_EQ(pairsWorseThanTruth(ours, withPairTre({}), 2.0), 0);
}

// A hand-made ground truth: 5 sections 4 µm apart at 0.5 µm/px, one lumen (a disc of radius 12 px)
// whose centre moves 10 px right per section — 5 µm per 4 µm of depth, a tilt of atan(1.25).
// `landmarks`: tissue landmarks written for every section (null where one falls into a gap).
GroundTruth tiltedVessel(const std::string& dir, const Json& landmarks = nullptr) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/masks");
  Json sections = Json::array();
  for (int i = 0; i < 5; ++i) {
    cv::Mat mask(64, 64, CV_8U, cv::Scalar(0));
    cv::circle(mask, {32, 32}, 12, cv::Scalar(255), cv::FILLED);
    const std::string file = "masks/s" + std::to_string(i) + ".png";
    cv::imwrite(dir + "/" + file, mask);
    const int x0 = 200 + 10 * i - 32, y0 = 300 - 32;
    sections.push_back(
        {{"file", "s" + std::to_string(i) + ".tif"},
         {"block_to_section", transformToJson(Transform::Identity())},
         {"z_um", 4.0 * i},
         {"vessels", {{{"id", "v1"}, {"mask", file}, {"mask_offset", {x0, y0}}, {"roi_center", {200.0, 300.0}}}}}});
    if (!landmarks.is_null()) sections.back()["vessels"][0]["roi_landmarks"] = landmarks[size_t(i)];
  }
  const Json gt = {{"mpp", 0.5}, {"vessels", {{{"id", "v1"}, {"roi", {100, 200, 200, 200}}}}}, {"sections", sections}};
  std::ofstream(dir + "/ground_truth.json") << gt.dump();
  return readGroundTruth(dir);
}

}  // namespace

// The truth's lumen centres give the vessel's true tilt; a registration that moves one section
// 10 px off has that section's centreline error 10 px and a different tilt; one that straightens
// the vessel (every lumen on the reference's) has tilt 0.
TEST(Evaluation, LumenCentreErrorAndTiltAgainstTheTruth) {
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/eval-tilt-" + std::to_string(::getpid());
  const GroundTruth truth = tiltedVessel(dir);
  const cv::Rect box(100, 200, 200, 200);
  std::vector<Transform> identity(5, Transform::Identity()), offOne = identity, straight = identity;
  offOne[3] = rigid(0, 6, 8);
  for (int i = 0; i < 5; ++i) straight[size_t(i)] = rigid(0, -10.0 * i, 0);
  const VesselEvaluation ev =
      evaluateVessel(truth, "v1", box, 0, {{"truth", identity}, {"off-one", offOne}, {"straightened", straight}});
  ASSERT_EQ(ev.variants.size(), 3u);
  const VariantScore &t = ev.variants[0], &o = ev.variants[1], &s = ev.variants[2];
  EXPECT_NEAR(t.tiltDeg, std::atan(1.25) * 180 / CV_PI, 0.1);
  EXPECT_NEAR(t.lumenCentre[2].x, 220.0, 0.05);
  EXPECT_NEAR(t.lumenCentre[2].y, 300.0, 0.05);
  EXPECT_NEAR(t.lumenErrorMedian, 0.0, 1e-9);
  ASSERT_EQ(o.lumenError.size(), 5u);
  EXPECT_NEAR(o.lumenError[3], 10.0, 0.05);
  EXPECT_NEAR(o.lumenError[2], 0.0, 1e-9);
  EXPECT_NEAR(o.lumenErrorP95, 10.0, 0.05);
  EXPECT_GT(std::abs(o.tiltDeg - t.tiltDeg), 1.0);
  EXPECT_NEAR(s.tiltDeg, 0.0, 0.1);
  EXPECT_NEAR(s.lumenError[4], 40.0, 0.05);
  std::filesystem::remove_all(dir);
}

// The ROI centre lies in the lumen: a rotation about it leaves its TRE at 0, while the tissue
// landmarks around it move. Four landmarks 60 px from the centre; section 2 turned 5° about the
// centre moves each by 2 · 60 · sin(2.5°) = 5.23 px against sections 1 and 3. A landmark missing in
// a section (null: a gap there) is left out of that section's pairs; older ground truth without
// landmarks gives NaN.
TEST(Evaluation, TissueLandmarksSeeARotationThatTheRoiCentreDoesNot) {
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/eval-landmarks-" + std::to_string(::getpid());
  Json ring = Json::array();
  for (int i = 0; i < 5; ++i) {
    Json s = {{260.0, 300.0}, {200.0, 360.0}, {140.0, 300.0}, {200.0, 240.0}};
    if (i == 3) s[1] = nullptr;
    ring.push_back(s);
  }
  const GroundTruth truth = tiltedVessel(dir, ring);
  ASSERT_EQ(truth.sections[3].vessels[0].landmarks.size(), 4u);
  EXPECT_TRUE(std::isnan(truth.sections[3].vessels[0].landmarks[1].x));
  std::vector<Transform> identity(5, Transform::Identity()), turned = identity;
  turned[2] = rigidAbout(5 * CV_PI / 180, 200, 300, 0, 0);
  const VesselEvaluation ev =
      evaluateVessel(truth, "v1", cv::Rect(100, 200, 200, 200), 0, {{"truth", identity}, {"turned", turned}});
  const VariantScore &t = ev.variants[0], &r = ev.variants[1];
  const double moved = 2 * 60 * std::sin(2.5 * CV_PI / 180);
  EXPECT_NEAR(r.pairTre[1], 0.0, 1e-6);  // the ROI centre does not see it
  EXPECT_NEAR(r.tissuePairTre[1], moved, 0.01);
  EXPECT_NEAR(r.tissuePairTre[2], moved, 0.01);  // three landmarks: the null one left out
  EXPECT_NEAR(r.tissuePairTre[0], 0.0, 1e-9);
  EXPECT_NEAR(r.tissueTre[2], moved, 0.01);
  EXPECT_NEAR(t.tissuePairTreMedian, 0.0, 1e-9);
  EXPECT_EQ(pairsWorseThanTruth(r.tissuePairTre, t.tissuePairTre, 2.0), 2);
  std::filesystem::remove_all(dir);

  const GroundTruth old = tiltedVessel(dir);
  const VesselEvaluation oldEv = evaluateVessel(old, "v1", cv::Rect(100, 200, 200, 200), 0, {{"truth", identity}});
  EXPECT_TRUE(std::isnan(oldEv.variants[0].tissuePairTreMedian));
  std::filesystem::remove_all(dir);
}

// A warp that moved the tissue around the ROI 6 px right in section 3: the tissue landmarks' own
// rigid motion ("truth-local") undoes it, the true rigid transforms do not. A registration that
// follows the tissue is 6 px off the global truth's lumen centre there and on the local truth's.
TEST(Evaluation, LocalTruthFollowsTheTissueLandmarks) {
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/eval-local-" + std::to_string(::getpid());
  Json ring = Json::array();
  for (int i = 0; i < 5; ++i) {
    const double dx = i == 3 ? 6 : 0;
    ring.push_back({{260.0 + dx, 300.0}, {200.0 + dx, 360.0}, {140.0 + dx, 300.0}, {200.0 + dx, 240.0}});
  }
  ring[1][2] = nullptr;  // 3 of 4 known in section 1: still fitted
  const GroundTruth truth = tiltedVessel(dir, ring);
  const std::vector<Transform> local = localTrueTransforms(truth, "v1", 0);
  ASSERT_EQ(local.size(), 5u);
  EXPECT_TRUE(local[3].isApprox(rigid(0, -6, 0), 1e-9));
  EXPECT_TRUE(local[1].isApprox(Transform::Identity(), 1e-9));
  EXPECT_TRUE(localTrueTransforms(truth, "no-such-vessel", 0).empty());
  const std::vector<Transform> identity(5, Transform::Identity());
  const VesselEvaluation ev = evaluateVessel(truth, "v1", cv::Rect(100, 200, 200, 200), 0,
                                             {{"truth", identity}, {"truth-local", local}, {"follows", local}});
  const VariantScore& follows = ev.variants[2];
  EXPECT_NEAR(follows.lumenError[3], 6.0, 0.05);
  EXPECT_NEAR(follows.lumenErrorLocal[3], 0.0, 1e-6);
  EXPECT_NEAR(follows.lumenErrorLocalMedian, 0.0, 1e-6);
  EXPECT_NEAR(ev.variants[0].lumenErrorLocal[3], 6.0, 0.05);
  EXPECT_NEAR(follows.tissuePairTre[2], 0.0, 1e-6);  // the landmarks brought together
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(localTrueTransforms(tiltedVessel(dir), "v1", 0).empty());  // no landmarks: no local truth
  std::filesystem::remove_all(dir);
}

}  // namespace wsi
