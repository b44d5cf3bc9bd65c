#include "core/preprocess/TissuePreprocessor.h"

#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "tests/core/preprocess/SyntheticTissue.h"

namespace wsi {
namespace {

double iou(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat i, u;
  cv::bitwise_and(a, b, i);
  cv::bitwise_or(a, b, u);
  return double(cv::countNonZero(i)) / std::max(1, cv::countNonZero(u));
}

TEST(TissuePreprocessor, RemovesDebrisAndKeepsTissue) {
  cv::Mat truth;
  cv::Mat img = test::drawTissue({512, 448}, {250, 230}, 150, 7, &truth);
  // Debris and stain outside the tissue: dark specks, a pen stroke, a blob in a corner.
  cv::circle(img, {30, 30}, 12, cv::Scalar(90, 60, 50), cv::FILLED);
  cv::circle(img, {480, 410}, 8, cv::Scalar(60, 60, 120), cv::FILLED);
  cv::line(img, {470, 40}, {500, 160}, cv::Scalar(50, 50, 90), 5);
  cv::ellipse(img, cv::Point(40, 400), cv::Size(22, 14), 30, 0, 360, cv::Scalar(150, 100, 120), cv::FILLED);
  test::addNoise(img, 6, 3);

  const PreprocessResult r = preprocessTissue(img, PreprocessParams{});
  ASSERT_EQ(r.status, StageStatus::Ok) << r.message;
  EXPECT_EQ(r.contoursKept, 1);
  EXPECT_GT(iou(r.tissueMask, truth), 0.95);
  // Debris is blanked to white in the cleaned image, tissue untouched.
  for (cv::Point p : {cv::Point(30, 30), cv::Point(480, 410), cv::Point(485, 100), cv::Point(40, 400)})
    EXPECT_EQ(r.cleanedRgb.at<cv::Vec3b>(p), cv::Vec3b(255, 255, 255)) << p;
  EXPECT_EQ(r.cleanedRgb.at<cv::Vec3b>(230, 250), img.at<cv::Vec3b>(230, 250));
}

TEST(TissuePreprocessor, KeepsTwoLargePiecesUnderOneHull) {
  cv::Mat a, b;
  cv::Mat img = test::drawTissue({600, 400}, {170, 200}, 100, 1, &a);
  const cv::Mat right = test::drawTissue({600, 400}, {440, 200}, 90, 2, &b);
  right.copyTo(img, b);
  const PreprocessResult r = preprocessTissue(img, PreprocessParams{});
  ASSERT_EQ(r.status, StageStatus::Ok);
  EXPECT_EQ(r.contoursKept, 2);
  cv::Mat both;
  cv::bitwise_or(a, b, both);
  cv::Mat covered;
  cv::bitwise_and(r.tissueMask, both, covered);
  EXPECT_GT(double(cv::countNonZero(covered)) / cv::countNonZero(both), 0.98);
  EXPECT_GT(iou(r.tissueMask, both), 0.85);          // the smoothed threshold grows small pieces by ~0.5 sigma
  EXPECT_EQ(r.hullMask.at<uint8_t>(200, 305), 255);  // the gap between the pieces is inside the hull
}

TEST(TissuePreprocessor, BlankImageIsFailedStatusNotException) {
  const cv::Mat white(300, 400, CV_8UC3, cv::Scalar(250, 250, 250));
  const PreprocessResult r = preprocessTissue(white, PreprocessParams{});
  EXPECT_EQ(r.status, StageStatus::Failed);
  EXPECT_NE(r.message.find("no tissue"), std::string::npos);
  EXPECT_THROW(preprocessTissue(cv::Mat(), PreprocessParams{}), UsageError);
}

TEST(TissuePreprocessor, DiskMorphologyMatchesOpenCv) {
  cv::Mat m = cv::Mat::zeros(120, 140, CV_8U);
  cv::rectangle(m, cv::Rect(20, 30, 40, 50), cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(66, 30, 40, 50), cv::Scalar(255), cv::FILLED);  // 6 px gap
  cv::circle(m, {120, 100}, 3, cv::Scalar(255), cv::FILLED);                // speck
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11});
  cv::Mat refClose, refOpen;
  cv::morphologyEx(m, refClose, cv::MORPH_CLOSE, kernel);
  cv::morphologyEx(m, refOpen, cv::MORPH_OPEN, kernel);
  cv::Mat diffClose, diffOpen;
  cv::absdiff(closeWithDisk(m, 5), refClose, diffClose);
  cv::absdiff(openWithDisk(m, 5), refOpen, diffOpen);
  EXPECT_LT(cv::countNonZero(diffClose), 40);  // the digital disks differ only at a few rim pixels
  EXPECT_LT(cv::countNonZero(diffOpen), 40);
  EXPECT_EQ(closeWithDisk(m, 5).at<uint8_t>(50, 63), 255);  // gap closed
  EXPECT_EQ(openWithDisk(m, 5).at<uint8_t>(100, 120), 0);   // speck removed
}

TEST(TissuePreprocessor, ParamsRoundTripAndValidate) {
  PreprocessParams p;
  p.sigmaPx = 4.5;
  p.keepAreaFraction = 0;
  const PreprocessParams q = Json(p).get<PreprocessParams>();
  EXPECT_EQ(q.sigmaPx, 4.5);
  EXPECT_EQ(q.keepAreaFraction, 0);
  EXPECT_TRUE(q.validate().empty());
  const PreprocessParams d = Json::parse(R"({"diskRadiusPx": 7})").get<PreprocessParams>();
  EXPECT_EQ(d.diskRadiusPx, 7);
  EXPECT_EQ(d.sigmaPx, 10);  // missing keys keep defaults
  p.sigmaPx = -1;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("sigmaPx: must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace wsi
