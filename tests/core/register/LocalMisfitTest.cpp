#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "core/register/LocalMisfit.h"
#include "tests/core/register/TexturedTissue.h"

using namespace wsi;
using wsi::test::texturedImage;

namespace {

RoiImage roiImage(const cv::Mat& rgb) {
  RegionalParams p;
  p.maxKeypoints = 1;  // the misfit uses the grey and tissue images only
  return describeRoi(rgb, p);
}

cv::Mat shifted(const cv::Mat& img, double dx, double dy) {
  cv::Mat out;
  cv::warpAffine(img, out, toCvAffine(rigid(0, dx, dy)), img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

constexpr double kResponse = 0.3;

}  // namespace

// Registered exactly: every block agrees within a fraction of a pixel.
TEST(LocalMisfit, AlignedBoxHasNoMisfit) {
  const cv::Mat img = texturedImage({400, 400}, 1);
  const LocalMisfit m = measureLocalMisfit(roiImage(img), roiImage(img), Transform::Identity(), 1.0, kResponse);
  ASSERT_EQ(m.blocks, 9);
  EXPECT_LT(m.centrePx, 0.2);
  EXPECT_LT(m.medianPx, 0.2);
  EXPECT_LT(m.maxPx, 0.3);
}

// The moving image 3 px right and 2 px down: the identity estimate leaves the whole box 3.6 px
// apart (every block), the true estimate none; at level 2 (ds 4) the same shift is 4× as many level-0 px.
TEST(LocalMisfit, WrongEstimateLeavesTheCentreApartInLevel0Px) {
  const cv::Mat img = texturedImage({400, 400}, 2);
  const RoiImage fixed = roiImage(img), moving = roiImage(shifted(img, 3, 2));
  const LocalMisfit wrong = measureLocalMisfit(fixed, moving, Transform::Identity(), 1.0, kResponse);
  EXPECT_NEAR(wrong.centrePx, std::hypot(3.0, 2.0), 0.4);
  EXPECT_NEAR(wrong.medianPx, std::hypot(3.0, 2.0), 0.4);
  EXPECT_NEAR(wrong.secondPx, std::hypot(3.0, 2.0), 0.6);
  const LocalMisfit right = measureLocalMisfit(fixed, moving, rigid(0, -3, -2), 1.0, kResponse);
  EXPECT_LT(right.maxPx, 0.5);
  const LocalMisfit level2 = measureLocalMisfit(fixed, moving, Transform::Identity(), 4.0, kResponse);
  EXPECT_NEAR(level2.centrePx, 4 * wrong.centrePx, 1e-9);
}

// Moved 18 px, beyond the ±16 px searched: a block's best match lies on the edge of the window,
// which is no peak (the correlation still rises outward), so no block reads a shift there — before,
// every block read ~16 px, and aligned pairs of a generated stack were flagged at a steady 20 px.
TEST(LocalMisfit, ABestMatchOnTheSearchEdgeIsNotCounted) {
  const cv::Mat img = texturedImage({400, 400}, 5);
  const LocalMisfit m =
      measureLocalMisfit(roiImage(img), roiImage(shifted(img, 18, 0)), Transform::Identity(), 1.0, kResponse);
  EXPECT_EQ(m.blocks, 0);
  EXPECT_FALSE(m.known());
}

// The right part of the section slid 8 px down (a tear or a fold beside the vessel): the centre
// still agrees, but the right-hand blocks are 8 px apart — two or more of them.
TEST(LocalMisfit, DeformedPartOfTheBoxShowsInTheSecondLargestBlock) {
  const cv::Mat img = texturedImage({480, 480}, 3);
  cv::Mat moving = img.clone();
  const cv::Rect right(300, 0, 180, 480);
  shifted(img, 0, 8)(right).copyTo(moving(right));
  const LocalMisfit m = measureLocalMisfit(roiImage(img), roiImage(moving), Transform::Identity(), 1.0, kResponse);
  EXPECT_LT(m.centrePx, 1.0);
  EXPECT_LT(m.medianPx, 1.0);
  EXPECT_GT(m.secondPx, 6.0);
  EXPECT_LT(m.secondPx, 10.0);
}

// Glass only (or no image): nothing to measure, and it says so.
TEST(LocalMisfit, NoTissueIsUnknown) {
  const cv::Mat glass(300, 300, CV_8UC3, cv::Scalar::all(245));
  const LocalMisfit m = measureLocalMisfit(roiImage(glass), roiImage(glass), Transform::Identity(), 1.0, kResponse);
  EXPECT_FALSE(m.known());
  EXPECT_TRUE(std::isnan(m.centrePx));
  EXPECT_FALSE(measureLocalMisfit(RoiImage{}, RoiImage{}, Transform::Identity(), 1.0, kResponse).known());
}
