// prepareSlice through a real SlideSource (a plain PNG opened by the slide factory).
#include <gtest/gtest.h>

#include "core/io/SlideFactory.h"
#include "core/register/WholeTissue.h"
#include "tests/core/common/TestPng.h"
#include "tests/core/preprocess/SyntheticTissue.h"

namespace wsi {
namespace {

using test::writePng;

TEST(WholeTissueSlide, PrepareSliceReadsTheAnalysisImageAndAlignsInLevel0) {
  const cv::Size size0(1024, 896);
  const cv::Mat clean = test::drawTissue(size0, {512, 448}, 190, 5);
  const Transform fixedToMoving = rigidAbout(-2.5, 512, 448, -130, 90);  // level-0 px
  cv::Mat moving = test::warpRgb(clean, fixedToMoving, size0), fixed = clean.clone();
  test::addNoise(fixed, 6, 1);
  test::addNoise(moving, 6, 2);
  const SlidePtr fs = openSlide(writePng(fixed, "wt-fixed.png"));
  const SlidePtr ms = openSlide(writePng(moving, "wt-moving.png"));

  WholeTissueParams params;
  params.analysisMaxSide = 256;
  const PreparedSlice f = prepareSlice(*fs, params, Progress::none());
  const PreparedSlice m = prepareSlice(*ms, params, Progress::none());
  ASSERT_EQ(f.status, StageStatus::Ok) << f.message;
  EXPECT_NEAR(f.downsample, 4.0, 0.01);
  EXPECT_EQ(f.level0Size, size0);
  EXPECT_EQ(std::max(f.segmented.cols, f.segmented.rows), 256);
  EXPECT_EQ(f.segmented.type(), CV_32F);

  const WholeTissueResult r = alignWholeTissue(f, m, params, Progress::none());
  ASSERT_EQ(r.status, StageStatus::Ok);
  const Transform truth = fixedToMoving.inverse();
  EXPECT_NEAR(std::remainder(r.angleDeg - rotationAngle(truth) * 180 / M_PI, 360.0), 0.0, 1.0);
  for (cv::Point2d p : {cv::Point2d(512, 448), cv::Point2d(350, 450), cv::Point2d(600, 300)})
    EXPECT_LT(cv::norm(apply(r.movingToFixed, p) - apply(truth, p)), 2.0 * f.downsample) << p;
}

}  // namespace
}  // namespace wsi
