#include "core/segment/Segmenter.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {
namespace {

// Three phases (darkness 40, 100, 160) inside a disc mask; `truth` holds 0, 1, 2.
struct ThreePhases {
  cv::Mat darkness, mask, truth;
};

ThreePhases threePhases(double noiseSigma, uint64_t seed) {
  ThreePhases t;
  const cv::Size size(320, 256);
  t.truth = cv::Mat::zeros(size, CV_8U);
  cv::rectangle(t.truth, cv::Rect(160, 0, 160, 256), cv::Scalar(1), cv::FILLED);
  cv::circle(t.truth, {110, 130}, 60, cv::Scalar(2), cv::FILLED);
  cv::ellipse(t.truth, cv::Point(230, 90), cv::Size(50, 25), 20, 0, 360, cv::Scalar(2), cv::FILLED);
  cv::rectangle(t.truth, cv::Rect(200, 170, 60, 50), cv::Scalar(0), cv::FILLED);
  t.mask = cv::Mat::zeros(size, CV_8U);
  cv::ellipse(t.mask, cv::Point(160, 128), cv::Size(150, 120), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  t.truth.convertTo(t.darkness, CV_32F, 60.0, 40.0);
  cv::Mat noise(size, CV_32F);
  cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0, noiseSigma);
  t.darkness += noise;
  return t;
}

double accuracy(const SegmentResult& r, const ThreePhases& t) {
  int good = 0;
  for (int y = 0; y < t.mask.rows; ++y)
    for (int x = 0; x < t.mask.cols; ++x)
      if (t.mask.at<uint8_t>(y, x)) good += r.labels.at<uint8_t>(y, x) == t.truth.at<uint8_t>(y, x);
  return double(good) / cv::countNonZero(t.mask);
}

TEST(MumfordShah, SeparatesThreeNoisyPhases) {
  const ThreePhases t = threePhases(20, 5);
  const SegmentResult r = segmentTissue(t.darkness, t.mask, SegmentParams{}, Progress::none());
  EXPECT_GT(accuracy(r, t), 0.95);
  ASSERT_EQ(r.means.size(), 3u);
  EXPECT_NEAR(r.means[0], 40, 6);
  EXPECT_NEAR(r.means[1], 100, 6);
  EXPECT_NEAR(r.means[2], 160, 6);
  // Output form: phase mean inside, exactly 0 outside.
  EXPECT_EQ(r.segmented.at<float>(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(r.segmented.at<float>(130, 110), float(r.means[r.labels.at<uint8_t>(130, 110)]));
}

TEST(MumfordShah, BeatsPixelwiseKMeansOnNoise) {
  const ThreePhases t = threePhases(20, 9);
  SegmentParams km;
  km.method = SegmentMethod::KMeans;
  const double accMs = accuracy(segmentTissue(t.darkness, t.mask, SegmentParams{}, Progress::none()), t);
  const double accKm = accuracy(segmentTissue(t.darkness, t.mask, km, Progress::none()), t);
  EXPECT_GT(accMs, accKm + 0.05);  // the boundary term removes the noise k-means cannot
}

TEST(MumfordShah, DeterministicForASeed) {
  const ThreePhases t = threePhases(25, 2);
  SegmentParams p;
  p.temperature = 3000;  // make the Monte Carlo moves matter up to the last sweep
  p.cooling = 1.0;
  const SegmentResult a = segmentTissue(t.darkness, t.mask, p, Progress::none());
  const SegmentResult b = segmentTissue(t.darkness, t.mask, p, Progress::none());
  EXPECT_EQ(cv::countNonZero(a.labels != b.labels), 0);
  p.seed = 99;
  const SegmentResult c = segmentTissue(t.darkness, t.mask, p, Progress::none());
  EXPECT_GT(cv::countNonZero(a.labels != c.labels), 0);  // the seed does drive the sampler
}

TEST(KMeans, SeparatesThreeMildlyNoisyPhasesDeterministically) {
  const ThreePhases t = threePhases(8, 4);
  SegmentParams p;
  p.method = SegmentMethod::KMeans;
  const SegmentResult a = segmentTissue(t.darkness, t.mask, p, Progress::none());
  const SegmentResult b = segmentTissue(t.darkness, t.mask, p, Progress::none());
  EXPECT_GT(accuracy(a, t), 0.97);
  EXPECT_EQ(cv::countNonZero(a.segmented != b.segmented), 0);
  EXPECT_EQ(a.segmented.at<float>(0, 0), 0.0f);
}

TEST(Segmenter, EmptyMaskGivesZeroImageAndBadInputThrows) {
  const ThreePhases t = threePhases(5, 1);
  const SegmentResult r = segmentTissue(t.darkness, cv::Mat::zeros(t.mask.size(), CV_8U), {}, Progress::none());
  EXPECT_EQ(cv::countNonZero(r.segmented), 0);
  EXPECT_THROW(segmentTissue(cv::Mat(), t.mask, {}, Progress::none()), UsageError);
  // An unknown method is refused where parameters are read, naming the key and the methods.
  try {
    paramsFromJson<SegmentParams>(Json{{"method", "watershed"}}, "segment.json");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("method: must be one of mumford-shah, kmeans, got \"watershed\""),
              std::string::npos)
        << e.what();
  }
}

TEST(Segmenter, CancelStops) {
  const ThreePhases t = threePhases(5, 1);
  CancelToken token;
  token.cancel();
  Progress progress(nullptr, &token);
  EXPECT_THROW(segmentTissue(t.darkness, t.mask, {}, progress), Cancelled);
}

TEST(SegmentParams, RoundTripAndValidate) {
  SegmentParams p;
  p.method = SegmentMethod::KMeans;
  p.phases = 4;
  p.seed = 12345678901ull;
  const SegmentParams q = Json(p).get<SegmentParams>();
  EXPECT_EQ(q.method, SegmentMethod::KMeans);
  EXPECT_EQ(Json(p)["method"], "kmeans");
  EXPECT_EQ(q.phases, 4);
  EXPECT_EQ(q.seed, 12345678901ull);
  EXPECT_EQ(Json::parse(R"({"mu": 5})").get<SegmentParams>().levels, 4);
  p.phases = 1;
  p.neighbours = 6;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("phases: must be in [2, 16], got 1"), std::string::npos);
  EXPECT_NE(problems[1].find("neighbours"), std::string::npos);
}

}  // namespace
}  // namespace wsi
