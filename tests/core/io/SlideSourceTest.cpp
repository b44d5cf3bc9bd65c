#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/ImageSource.h"
#include "core/io/OpenSlideSource.h"
#include "tests/core/io/IoTestUtil.h"

namespace wsi {
namespace {

TEST(SlideSource, ImagePyramidLevels) {
  const ImageSource s("mem", test::patternImage(1000, 600));
  ASSERT_EQ(s.levelCount(), 3);  // 1000, 500, 250
  EXPECT_EQ(s.levelSize(1), cv::Size(500, 300));
  EXPECT_EQ(s.levelSize(2), cv::Size(250, 150));
  EXPECT_DOUBLE_EQ(s.level(2).downsample, 4.0);
  EXPECT_EQ(s.bestLevelForDownsample(0.5), 0);
  EXPECT_EQ(s.bestLevelForDownsample(3.9), 1);
  EXPECT_EQ(s.bestLevelForDownsample(4.0), 2);
  EXPECT_EQ(s.bestLevelForDownsample(100), 2);
  EXPECT_THROW(s.level(3), UsageError);
}

TEST(SlideSource, ReadRegionAtExactSizes) {
  const ImageSource s("mem", test::patternImage(1000, 600));
  EXPECT_EQ(s.readRegionAt(3.0, cv::Rect(10, 20, 100, 50)).size(), cv::Size(33, 17));
  EXPECT_EQ(s.readRegionAt(2.0, cv::Rect(0, 0, 1000, 600)).size(), cv::Size(500, 300));
  EXPECT_EQ(s.readRegionAt(5.5, cv::Rect(7, 3, 555, 111)).size(), cv::Size(101, 20));
  EXPECT_EQ(s.readRegionAt(0.5, cv::Rect(7, 3, 50, 40)).size(), cv::Size(100, 80));
  EXPECT_THROW(s.readRegionAt(0, cv::Rect(0, 0, 10, 10)), UsageError);
}

TEST(SlideSource, ReadRegionAtMatchesAreaResize) {
  const cv::Mat img = test::patternImage(1000, 600);
  const ImageSource s("mem", img);
  // Aligned and unaligned regions against OpenCV's area resize of the same level-0 pixels.
  for (const double ds : {2.0, 3.0, 6.0}) {
    const cv::Rect r(60, 30, 600, 480);
    cv::Mat expected;
    cv::resize(img(r), expected, cv::Size(int(600 / ds), int(480 / ds)), 0, 0, cv::INTER_AREA);
    EXPECT_LT(test::meanAbsDiff(s.readRegionAt(ds, r), expected), 1.0) << "ds " << ds;
  }
  const cv::Rect odd(13, 7, 300, 240);  // origin not on a level-1 pixel: box-filter path
  cv::Mat expected;
  cv::resize(img(odd), expected, cv::Size(100, 80), 0, 0, cv::INTER_AREA);
  EXPECT_LT(test::meanAbsDiff(s.readRegionAt(3.0, odd), expected), 1.5);
}

TEST(SlideSource, ReadRegionAtUpsamplesBilinear) {
  const cv::Mat img = test::patternImage(300, 200);
  const ImageSource s("mem", img);
  const cv::Rect r(40, 30, 50, 40);
  const cv::Mat up = s.readRegionAt(0.7, r);  // 71 x 57, not a whole number of source pixels
  ASSERT_EQ(up.size(), cv::Size(71, 57));
  cv::Mat expected;
  cv::resize(img(r), expected, up.size(), 0, 0, cv::INTER_LINEAR);
  EXPECT_LT(test::meanAbsDiff(up, expected), 2.0);
}

TEST(SlideSource, OutsideIsWhite) {
  const ImageSource s("mem", cv::Mat(100, 100, CV_8UC3, cv::Scalar(10, 20, 30)));
  const cv::Mat m = s.readRegion(0, cv::Rect(-50, 50, 100, 100));
  ASSERT_EQ(m.size(), cv::Size(100, 100));
  EXPECT_EQ(m.at<cv::Vec3b>(10, 10), cv::Vec3b(255, 255, 255));  // left of the image
  EXPECT_EQ(m.at<cv::Vec3b>(70, 10), cv::Vec3b(255, 255, 255));  // below
  EXPECT_EQ(m.at<cv::Vec3b>(10, 70), cv::Vec3b(10, 20, 30));
  const cv::Mat far = s.readRegionAt(2.0, cv::Rect(500, 500, 40, 40));
  EXPECT_EQ(cv::countNonZero(far.reshape(1) != 255), 0);
}

TEST(SlideSource, Thumbnail) {
  const ImageSource s("mem", test::patternImage(1000, 600));
  double ds = 0;
  const cv::Mat t = s.thumbnail(200, &ds);
  EXPECT_DOUBLE_EQ(ds, 5.0);
  EXPECT_EQ(t.size(), cv::Size(200, 120));
}

TEST(SlideSource, MppFromProperties) {
  using Props = std::map<std::string, std::string>;
  EXPECT_DOUBLE_EQ(*mppFromProperties(Props{{"openslide.mpp-x", "0.25"}, {"tiff.XResolution", "10"}}, 'x'), 0.25);
  EXPECT_NEAR(*mppFromProperties(Props{{"tiff.YResolution", "20000"}, {"tiff.ResolutionUnit", "centimeter"}}, 'y'), 0.5,
              1e-12);
  EXPECT_NEAR(*mppFromProperties(Props{{"tiff.XResolution", "101600"}, {"tiff.ResolutionUnit", "inch"}}, 'x'), 0.25,
              1e-12);
  // placeholder resolution (10 px/cm = 1000 um/px), no unit, unparsable: unknown
  EXPECT_FALSE(mppFromProperties(Props{{"tiff.XResolution", "10"}, {"tiff.ResolutionUnit", "centimeter"}}, 'x'));
  EXPECT_FALSE(mppFromProperties(Props{{"tiff.XResolution", "20000"}}, 'x'));
  EXPECT_FALSE(mppFromProperties(Props{{"openslide.mpp-x", "abc"}}, 'x'));
}

}  // namespace
}  // namespace wsi
