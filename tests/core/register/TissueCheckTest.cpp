#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/io/SlideFactory.h"
#include "core/register/FineStage.h"
#include "core/register/TissueCheck.h"
#include "tests/core/common/TestPng.h"
#include "tests/core/register/TexturedTissue.h"

namespace wsi {
namespace {

// The shift is the mean over the box's central half: a translation moves every point by its length,
// a rotation about the box centre moves the points by their distance from it.
TEST(TissueCheck, CentralShiftIsTheMeanMotionOfTheBoxsCentralHalf) {
  const cv::Rect box(100, 200, 400, 800);
  EXPECT_NEAR(centralShiftPx(identity(), box), 0.0, 1e-12);
  EXPECT_NEAR(centralShiftPx(rigid(0, 3.0, -4.0), box), 5.0, 1e-9);
  const double turn = 0.01;  // rad about the box centre: a point r px from it moves 2 r sin(turn / 2)
  double expected = 0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) expected += std::hypot(i * 50.0, j * 100.0) * 2 * std::sin(turn / 2) / 25;
  EXPECT_NEAR(centralShiftPx(rigidAbout(turn, 300, 600, 0, 0), box), expected, 1e-9);
}

// Two sections of the same textured tissue, the moving one turned 3° and stretched 4 % about the ROI
// centre. The right rigid result (the turn) cannot follow the stretch: the check, measured after it,
// reads about the stretch's own shift and flags it. Where the result is the whole motion, nothing is
// flagged.
TEST(TissueCheck, FlagsARigidResultThatTheTissueDoesNotFollow) {
  const cv::Size size(900, 860);
  const cv::Mat fixed = test::texturedImage(size, 5);
  const cv::Rect roi(150, 130, 600, 600);
  const cv::Point2d c(450, 430);
  Transform stretch = identity();
  stretch(0, 0) = stretch(1, 1) = 1.04;
  stretch(0, 2) = c.x * (1 - 1.04);
  stretch(1, 2) = c.y * (1 - 1.04);
  const Transform turn = rigidAbout(0.05, c.x, c.y, 0, 0);
  const Transform motion = turn * stretch;  // section point p shows the fixed content at motion(p)
  cv::Mat moving;
  cv::warpAffine(fixed, moving, toCvAffine(motion), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar::all(255));
  const SlidePtr f = openSlide(test::writePng(fixed, "check-fixed.png"));
  const SlidePtr m = openSlide(test::writePng(moving, "check-stretched.png"));
  const RegionalParams regional;
  const FineGate gate{&regional, {}, {}};
  const TissueCheckParams params;
  const double truth = centralShiftPx(stretch, roi);
  ASSERT_GT(truth, params.flagShiftPx);

  const TissueCheck moved = checkTissue(*f, identity(), *m, turn, roi, FineParams{}, params, Progress::none(), gate);
  ASSERT_EQ(moved.status, StageStatus::Ok) << moved.message;
  EXPECT_NEAR(moved.shiftPx, truth, 0.25 * truth);
  EXPECT_TRUE(moved.flagged);
  EXPECT_NE(moved.message.find("estimate kept"), std::string::npos) << moved.message;

  const TissueCheck same = checkTissue(*f, identity(), *m, motion, roi, FineParams{}, params, Progress::none(), gate);
  ASSERT_EQ(same.status, StageStatus::Ok) << same.message;
  EXPECT_LT(same.shiftPx, 1.0);
  EXPECT_FALSE(same.flagged);

  TissueCheckParams off = params;
  off.enabled = false;
  const TissueCheck skipped =
      checkTissue(*f, identity(), *m, identity(), roi, FineParams{}, off, Progress::none(), gate);
  EXPECT_EQ(skipped.status, StageStatus::Skipped);
  EXPECT_TRUE(std::isnan(skipped.shiftPx));
}

TEST(TissueCheck, InvalidSettingsAreNamed) {
  TissueCheckParams p;
  EXPECT_TRUE(p.validate().empty());
  p.flagShiftPx = 0;
  p.maxSidePx = 10;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("maxSidePx"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("flagShiftPx"), std::string::npos) << problems[1];
}

}  // namespace
}  // namespace wsi
