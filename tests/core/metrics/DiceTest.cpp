// core/metrics directly (issue 16): the similarity index on masks with a known overlap, the
// "non-zero = inside" rule for any mask values, and the summary statistics with NaN entries.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/Error.h"
#include "core/metrics/Dice.h"

namespace wsi {
namespace {

cv::Mat box(cv::Size size, const cv::Rect& r, int value = 255) {
  cv::Mat m(size, CV_8U, cv::Scalar(0));
  m(r).setTo(value);
  return m;
}

TEST(Dice, KnownOverlaps) {
  const cv::Size s(100, 80);
  const cv::Mat a = box(s, {10, 10, 40, 20});  // 800 px
  EXPECT_DOUBLE_EQ(dice(a, a), 1.0);
  EXPECT_DOUBLE_EQ(dice(a, box(s, {60, 10, 20, 20})), 0.0);               // disjoint
  EXPECT_DOUBLE_EQ(dice(a, box(s, {30, 10, 40, 20})), 0.5);               // half of each: 2·400 / 1600
  EXPECT_DOUBLE_EQ(dice(a, box(s, {10, 10, 20, 20})), 2.0 * 400 / 1200);  // one inside the other
  EXPECT_DOUBLE_EQ(dice(a, cv::Mat(s, CV_8U, cv::Scalar(0))), 0.0);       // one empty
  EXPECT_TRUE(std::isnan(dice(cv::Mat(s, CV_8U, cv::Scalar(0)), cv::Mat(s, CV_8U, cv::Scalar(0)))));
}

TEST(Dice, AnyNonZeroValueIsInside) {
  // Imported label masks hold 1, 2 or 255: the overlap must not depend on the values' bits.
  const cv::Size s(64, 64);
  EXPECT_DOUBLE_EQ(dice(box(s, {0, 0, 32, 32}, 1), box(s, {0, 0, 32, 32}, 2)), 1.0);
  EXPECT_DOUBLE_EQ(dice(box(s, {0, 0, 32, 32}, 1), box(s, {16, 0, 32, 32}, 254)), 0.5);
}

TEST(Dice, SizeMismatchIsAUsageError) {
  EXPECT_THROW(dice(cv::Mat(10, 10, CV_8U, cv::Scalar(255)), cv::Mat(10, 11, CV_8U, cv::Scalar(255))), UsageError);
}

TEST(Dice, StatisticsSkipNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MeanStd s = meanStd({0.5, nan, 1.0, 0.0});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_NEAR(s.std, std::sqrt(1.0 / 6.0), 1e-12);  // population std of 0, 0.5, 1
  EXPECT_TRUE(std::isnan(meanStd({nan}).mean));
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, nan, 1, 3, 2}), 2.5);  // even count after NaN is dropped
  EXPECT_TRUE(std::isnan(median({})));
}

}  // namespace
}  // namespace wsi
