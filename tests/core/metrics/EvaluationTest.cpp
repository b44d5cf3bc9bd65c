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
GroundTruth tiltedVessel(const std::string& dir) {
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

}  // namespace wsi
