#include <gtest/gtest.h>

#include <cmath>

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/common/Transform.h"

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

TEST(Transform, LevelScalingIsConjugationByDownsample) {
  const Transform atLevel3 = rigid(0.3, 5, -2);  // in level-3 px (downsample 8)
  const Transform t0 = levelToLevel0(atLevel3, 8.0);
  EXPECT_NEAR(rotationAngle(t0), 0.3, 1e-12);  // rotation unchanged
  EXPECT_NEAR(t0(0, 2), 40, 1e-12);            // translation scaled by 8
  EXPECT_NEAR(t0(1, 2), -16, 1e-12);
  // A level-3 point maps consistently: scale up, apply t0 == apply at level 3, scale up.
  const Eigen::Vector2d p3(12.5, 7.25);
  EXPECT_TRUE(apply(t0, p3 * 8.0).isApprox(apply(atLevel3, p3) * 8.0));
  EXPECT_TRUE(level0ToLevel(t0, 8.0).isApprox(atLevel3));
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
