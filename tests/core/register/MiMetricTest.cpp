#include "core/register/MiMetric.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

// Smooth noise inside a disc, 0 outside; the mask is the disc.
cv::Mat texturedDisc(cv::Size size, double radius, unsigned seed, cv::Mat& mask) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 1);
  cv::GaussianBlur(noise, noise, cv::Size(), 3);
  mask = cv::Mat::zeros(size, CV_8U);
  cv::circle(mask, cv::Point(size.width / 2, size.height / 2), int(radius), cv::Scalar(255), cv::FILLED);
  cv::Mat out = cv::Mat::zeros(size, CV_32F);
  noise.copyTo(out, mask);
  return out;
}

cv::Mat warp(const cv::Mat& img, const Transform& t, int interpolation) {
  cv::Mat out;
  cv::warpAffine(img, out, toCvAffine(t), img.size(), interpolation, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

// The p-th percentile of the masked values (the k-th smallest, k = ⌊p/100 · (n − 1)⌋).
double percentile(const cv::Mat& img, const cv::Mat& mask, double p) {
  std::vector<float> v;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      if (mask.at<uchar>(y, x)) v.push_back(img.at<float>(y, x));
  std::sort(v.begin(), v.end());
  return v[size_t(p / 100.0 * double(v.size() - 1))];
}

// MI over the pixels where both masks are set, written out as MiMetric's header defines it: bins
// between each image's 1st and 99th percentile, the fixed value in its nearest bin, the moving value
// split between its two nearest bins.
double referenceMi(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask, int bins) {
  const double loA = percentile(a, mask, 1), hiA = percentile(a, mask, 99);
  const double loB = percentile(b, mask, 1), hiB = percentile(b, mask, 99);
  std::vector<double> joint(size_t(bins * bins), 0), pa(size_t(bins), 0), pb(size_t(bins), 0);
  double n = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const double va = std::clamp((a.at<float>(y, x) - loA) / (hiA - loA) * (bins - 1), 0.0, bins - 1 - 1e-3);
      const double vb = std::clamp((b.at<float>(y, x) - loB) / (hiB - loB) * (bins - 1), 0.0, bins - 1 - 1e-3);
      const int i = int(std::lround(va)), j = int(vb);
      joint[size_t(i * bins + j)] += 1 - (vb - j), joint[size_t(i * bins + j + 1)] += vb - j;
      n += 1;
    }
  for (int i = 0; i < bins; ++i)
    for (int j = 0; j < bins; ++j)
      pa[size_t(i)] += joint[size_t(i * bins + j)], pb[size_t(j)] += joint[size_t(i * bins + j)];
  double mi = 0;
  for (int i = 0; i < bins; ++i)
    for (int j = 0; j < bins; ++j)
      if (const double p = joint[size_t(i * bins + j)]; p > 0)
        mi += p / n * std::log(p * n / (pa[size_t(i)] * pb[size_t(j)]));
  return mi;
}

TEST(MiMetric, AtIdentityItIsTheMutualInformationOfTheTwoImages) {
  cv::Mat mask, mask2;
  const cv::Mat fixed = texturedDisc({160, 140}, 60, 3, mask);
  const cv::Mat other = texturedDisc({160, 140}, 60, 4, mask2);
  const cv::Mat related = 0.5 * fixed + 0.5 * other;
  const MiMetric self(fixed, mask, fixed, mask, 0.0), half(fixed, mask, related, mask, 0.0),
      none(fixed, mask, other, mask, 0.0);
  EXPECT_NEAR(self.score(Transform::Identity()), referenceMi(fixed, fixed, mask, 32), 1e-4);
  EXPECT_NEAR(half.score(Transform::Identity()), referenceMi(fixed, related, mask, 32), 1e-4);
  EXPECT_NEAR(none.score(Transform::Identity()), referenceMi(fixed, other, mask, 32), 1e-4);
  EXPECT_GT(half.score(Transform::Identity()), 2.0 * none.score(Transform::Identity()));
}

TEST(MiMetric, PeaksAtTheTrueTransformOfARestainedImage) {
  cv::Mat fm;
  const cv::Mat fixed = texturedDisc({200, 180}, 70, 1, fm);
  const Transform truth = rigidAbout(0.2, 100, 90, 6, -4);  // moving -> fixed
  const cv::Mat moving = warp(fixed, truth.inverse(), cv::INTER_LINEAR),
                mm = warp(fm, truth.inverse(), cv::INTER_NEAREST);
  cv::Mat restained;
  cv::exp(-2.0 * moving, restained);  // another stain: a non-linear, inverted relation
  const MiMetric metric(fixed, fm, restained, mm, 1.0);
  const double atTruth = metric.score(truth);
  EXPECT_GT(atTruth, 0.5);
  for (const Transform& off :
       std::vector<Transform>{rigidAbout(0.2, 100, 90, 8, -4), rigidAbout(0.2, 100, 90, 6, -2),
                              rigidAbout(0.23, 100, 90, 6, -4), Transform(Transform::Identity())})
    EXPECT_LT(metric.score(off), 0.9 * atTruth);
}

TEST(MiMetric, ASampledGridScoresLikeEveryPixel) {
  cv::Mat fm;
  const cv::Mat fixed = texturedDisc({300, 300}, 130, 5, fm);
  const Transform truth = rigidAbout(-0.1, 150, 150, 3.5, 2.25);
  const cv::Mat moving = warp(fixed, truth.inverse(), cv::INTER_LINEAR),
                mm = warp(fm, truth.inverse(), cv::INTER_NEAREST);
  const MiMetric all(fixed, fm, moving, mm, 1.0), sampled(fixed, fm, moving, mm, 1.0, 5000);
  for (const Transform& t :
       std::vector<Transform>{truth, rigidAbout(-0.1, 150, 150, 5.5, 2.25), rigidAbout(-0.05, 150, 150, 3.5, 2.25)})
    EXPECT_NEAR(sampled.score(t), all.score(t), 0.05 * all.score(truth));
  EXPECT_GT(sampled.score(truth), sampled.score(rigidAbout(-0.1, 150, 150, 4.5, 2.25)));
}

TEST(MiMetric, NoOverlapScoresZeroAndAPartialOneLess) {
  cv::Mat fm;
  const cv::Mat fixed = texturedDisc({120, 120}, 50, 2, fm);
  const MiMetric metric(fixed, fm, fixed, fm, 0.0);
  EXPECT_EQ(metric.score(rigid(0, 500, 0)), 0.0);
  // Overlap under half of the disc: scaled down by the overlap.
  EXPECT_LT(metric.score(rigid(0, 70, 0)), 0.5 * metric.score(Transform::Identity()));
}

}  // namespace
}  // namespace wsi
