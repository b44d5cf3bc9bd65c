#include <gtest/gtest.h>

#include <cmath>

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/common/Transform.h"

#include <opencv2/imgproc.hpp>

using namespace wsi;

// The composition order of the whole product, written once: F* = F0 · F1 · … · Fk applies Fk first.
TEST(Transform, CompositionAppliesRightmostFirst) {
  const Transform shift = rigid(0, 10, 0);
  const Transform turn = rigid(M_PI / 2, 0, 0);
  const Eigen::Vector2d p(1, 0);
  // turn first: (1,0) -> (0,1), then shift -> (10,1)
  EXPECT_TRUE(apply(compose(shift, turn), p).isApprox(Eigen::Vector2d(10, 1)));
  // shift first: (11,0), then turn -> (0,11)
  EXPECT_TRUE(apply(compose(turn, shift), p).isApprox(Eigen::Vector2d(0, 11)));
}

TEST(Transform, LevelScalingIsConjugationByPixelCentres) {
  const Transform atLevel3 = rigid(0.3, 5, -2);  // in level-3 px (downsample 8)
  const Transform t0 = levelToLevel0(atLevel3, 8.0);
  EXPECT_NEAR(rotationAngle(t0), 0.3, 1e-12);  // rotation unchanged
  // A pure shift scales by the downsample.
  EXPECT_TRUE(levelToLevel0(rigid(0, 5, -2), 8.0).isApprox(rigid(0, 40, -16)));
  // Level-3 pixel j is centred on level-0 8·j + 3.5: mapping its centre up, applying t0, equals
  // applying the level transform and mapping up.
  const Eigen::Vector2d p3(12.5, 7.25);
  const auto up = [](const Eigen::Vector2d& p) { return Eigen::Vector2d(8 * p.x() + 3.5, 8 * p.y() + 3.5); };
  EXPECT_LT((apply(t0, up(p3)) - up(apply(atLevel3, p3))).norm(), 1e-9);
  EXPECT_TRUE(level0ToLevel(t0, 8.0).isApprox(atLevel3));
  EXPECT_TRUE((pixelScale(8.0) * pixelScale(1.0 / 8.0)).isApprox(Transform::Identity()));
}

// The pixel-centre convention is the one of area downsampling: a bright square whose level-0
// centre is known is found, after an 8x area reduction, at the level-3 position that pixelScale
// maps back onto that centre (a plain ×8 scaling would be 3.5 px off).
TEST(Transform, PixelScaleMatchesAreaDownsampling) {
  cv::Mat level0(512, 512, CV_32F, cv::Scalar(0));
  level0(cv::Rect(203, 301, 16, 16)).setTo(1.0f);  // centre (210.5, 308.5)
  cv::Mat level3;
  cv::resize(level0, level3, cv::Size(64, 64), 0, 0, cv::INTER_AREA);
  const cv::Moments m = cv::moments(level3);
  const Eigen::Vector2d c3(m.m10 / m.m00, m.m01 / m.m00);
  const Eigen::Vector2d c0 = apply(pixelScale(8.0), c3);
  EXPECT_NEAR(c0.x(), 210.5, 0.05);
  EXPECT_NEAR(c0.y(), 308.5, 0.05);
  EXPECT_GT(std::abs(c3.x() * 8 - 210.5), 3.0);
}

TEST(Transform, RigidAboutKeepsCentreFixedWithoutTranslation) {
  const Transform t = rigidAbout(1.1, 100, 50, 0, 0);
  EXPECT_TRUE(apply(t, Eigen::Vector2d(100, 50)).isApprox(Eigen::Vector2d(100, 50)));
  EXPECT_NEAR(rotationAngle(t), 1.1, 1e-12);
}

TEST(Transform, JsonRoundTripAndRejection) {
  const Transform t = rigid(-2.5, 1234.5, -7.25);
  EXPECT_TRUE(transformFromJson(transformToJson(t), "t").isApprox(t));
  EXPECT_THROW(transformFromJson(Json::parse("[[1,0,0],[0,1,0]]"), "t.json"), UsageError);
  Json bad = transformToJson(t);
  bad[0][0] = "x";
  EXPECT_THROW(transformFromJson(bad, "t.json"), UsageError);
  try {
    transformFromJson(Json::parse("[1,2]"), "t.json");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos);
  }
}
