#include "core/stain/StainSeparation.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

#include "core/common/Error.h"
#include "core/stain/DensityTissueMask.h"

namespace wsi {
namespace {

// RGB of a pixel holding `amounts` (OD units) of the stains `v` (Beer–Lambert).
cv::Vec3b render(const std::vector<cv::Vec3d>& v, const std::vector<double>& amounts) {
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) {
    double od = 0;
    for (size_t s = 0; s < v.size(); ++s) od += v[s][c] * amounts[s];
    out[c] = cv::saturate_cast<uchar>(256.0 * std::pow(10.0, -od) - 1.0);
  }
  return out;
}

cv::Vec3d rotated(const cv::Vec3d& v, const cv::Vec3d& towards, double deg) {
  const cv::Vec3d u = v / cv::norm(v);
  cv::Vec3d w = towards - u * u.dot(towards);
  w /= cv::norm(w);
  const double a = deg * CV_PI / 180;
  return u * std::cos(a) + w * std::sin(a);
}

double angleDeg(const cv::Vec3d& a, const cv::Vec3d& b) {
  return std::acos(std::clamp(a.dot(b) / cv::norm(a) / cv::norm(b), -1.0, 1.0)) * 180 / CV_PI;
}

// An image of random mixtures of the given stains (amounts up to `maxAmount` each), on glass.
cv::Mat mixtures(const std::vector<cv::Vec3d>& v, double maxAmount, unsigned seed, cv::Mat* hTruth = nullptr) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, maxAmount);
  cv::Mat img(120, 160, CV_8UC3), h(120, 160, CV_32F);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      std::vector<double> a(v.size());
      for (double& ai : a) ai = u(rng);
      if (x < 20) std::fill(a.begin(), a.end(), 0.0);  // glass
      img.at<cv::Vec3b>(y, x) = render(v, a);
      h.at<float>(y, x) = float(a[0]);
    }
  if (hTruth) *hTruth = h;
  return img;
}

TEST(StainSeparation, DeconvolutionRecoversTheHematoxylinAmountWhateverTheOtherStains) {
  const StainVectors ref;
  for (const auto& others : {std::vector<cv::Vec3d>{ref.eosin}, std::vector<cv::Vec3d>{ref.dab},
                             std::vector<cv::Vec3d>{ref.eosin, ref.dab}}) {
    std::vector<cv::Vec3d> v{ref.hematoxylin};
    v.insert(v.end(), others.begin(), others.end());
    cv::Mat truth;
    const cv::Mat rgb = mixtures(v, 0.8, 3, &truth);
    const cv::Mat h = hematoxylinAmount(rgb, StainBasis{});
    cv::Mat err;
    cv::absdiff(h, truth, err);
    // 8-bit quantisation limits the precision where the light is dim (large amounts).
    EXPECT_LT(cv::mean(err)[0], 0.02) << others.size() << " other stain(s)";
  }
}

TEST(StainSeparation, EstimatesAShiftedHematoxylinAndKeepsTheReferenceWhenImplausible) {
  const StainVectors ref;
  const cv::Vec3d h = rotated(ref.hematoxylin, ref.dab, 8.0);  // this slide's hematoxylin is bluer
  const cv::Mat rgb = mixtures({h, ref.eosin}, 1.0, 5);
  const StainBasis b = estimateStainBasis(rgb, cv::Mat(), StainParams{});
  ASSERT_TRUE(b.estimated) << b.note;
  EXPECT_LT(angleDeg(b.vectors.hematoxylin, h), 3.0);
  EXPECT_NEAR(b.angleDeg, 8.0, 3.0);

  StainParams off;
  off.estimateHematoxylin = false;
  EXPECT_FALSE(estimateStainBasis(rgb, cv::Mat(), off).estimated);
  // One stain only: the two Macenko extremes coincide, so no estimate is trusted.
  const StainBasis single = estimateStainBasis(mixtures({ref.dab}, 1.0, 6), cv::Mat(), StainParams{});
  EXPECT_FALSE(single.estimated);
  EXPECT_FALSE(single.note.empty());
  EXPECT_LT(angleDeg(single.vectors.hematoxylin, ref.hematoxylin), 1e-6);
}

TEST(StainSeparation, StainImageIsGlassWhiteAndDarkWhereTheStainIs) {
  const StainVectors ref;
  cv::Mat rgb(10, 20, CV_8UC3, cv::Scalar::all(250));
  rgb(cv::Rect(10, 0, 10, 10)).setTo(render({ref.hematoxylin}, {0.6}));
  const cv::Mat g = stainImage(rgb, StainChannel::Hematoxylin, StainBasis{});
  EXPECT_GT(g.at<uchar>(5, 2), 240);
  EXPECT_NEAR(g.at<uchar>(5, 15), 255 * std::pow(10.0, -0.6), 6);
  const cv::Mat e = stainImage(mixtures({ref.eosin}, 1.0, 7), StainChannel::Hematoxylin, StainBasis{});
  EXPECT_GT(cv::mean(e)[0], 235);  // eosin alone leaves the hematoxylin image nearly white
  EXPECT_THROW(enumFromName<StainChannel>("haematoxylin-ish", "channel"), UsageError);
  EXPECT_EQ(enumFromName<StainChannel>("optical-density", "channel"), StainChannel::OpticalDensity);
}

TEST(DensityTissueMask, FindsPaleTissueOnGlassAndTissueThatFillsTheFrame) {
  const StainVectors ref;
  cv::Mat rgb(200, 300, CV_8UC3, cv::Scalar(245, 244, 246));
  cv::circle(rgb, {150, 100}, 70, render({ref.hematoxylin, ref.dab}, {0.06, 0.04}), cv::FILLED);  // pale IHC
  const cv::Mat m = densityTissueMask(meanOpticalDensity(rgb));
  EXPECT_EQ(m.at<uchar>(100, 150), 255);
  EXPECT_EQ(m.at<uchar>(10, 10), 0);
  EXPECT_NEAR(cv::countNonZero(m) / (CV_PI * 70 * 70), 1.0, 0.1);
  // No glass at all: dark and pale tissue both count.
  cv::Mat full(200, 300, CV_8UC3);
  for (int x = 0; x < 300; ++x) full.col(x).setTo(render({ref.hematoxylin, ref.eosin}, {0.1 + x / 300.0, 0.2}));
  EXPECT_GT(cv::countNonZero(densityTissueMask(meanOpticalDensity(full))), 0.9 * full.total());
}

}  // namespace
}  // namespace wsi
