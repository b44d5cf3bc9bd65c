#include "core/register/FineMI.h"

#include <cmath>
#include <cstdlib>
#include <ctime>

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {
namespace {

// Smooth noise plus blobs, CV_8U, deterministic.
cv::Mat texture(int size, int seed) {
  cv::RNG rng(static_cast<uint64_t>(seed));
  cv::Mat noise(size, size, CV_32F);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 3.0);
  cv::normalize(noise, noise, 40, 200, cv::NORM_MINMAX);
  cv::Mat img;
  noise.convertTo(img, CV_8U);
  for (int i = 0; i < 40; ++i) {
    const cv::Point c(rng.uniform(0, size), rng.uniform(0, size));
    cv::circle(img, c, rng.uniform(4, 20), cv::Scalar(rng.uniform(0, 255)), cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0);
  return img;
}

// Rotation 3 deg, scale 1.03, shear 0.02 about the image centre, then translation (4, -3).
Transform knownAffine(int size) {
  const double a = 3.0 * CV_PI / 180.0, s = 1.03, c = 0.5 * (size - 1);
  Eigen::Matrix2d rot, shear;
  rot << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  shear << 1, 0.02, 0, 1;
  const Eigen::Matrix2d m = s * rot * shear;
  Transform t = Transform::Identity();
  t.topLeftCorner<2, 2>() = m;
  t.topRightCorner<2, 1>() = Eigen::Vector2d(c, c) - m * Eigen::Vector2d(c, c) + Eigen::Vector2d(4, -3);
  return t;
}

// Content at fixed x appears in the moving image at w(x): moving(y) = fixed(w^-1 y).
cv::Mat warpForward(const cv::Mat& img, const Transform& w) {
  cv::Mat out;
  cv::warpAffine(img, out, toCvAffine(w), img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

// RMS distance between two transforms' images of the points of a region (every 4th px).
double rmsError(const Transform& a, const Transform& b, const cv::Rect& region) {
  double sum = 0;
  int n = 0;
  for (int y = region.y; y < region.br().y; y += 4)
    for (int x = region.x; x < region.br().x; x += 4) {
      sum += (apply(a, Eigen::Vector2d(x, y)) - apply(b, Eigen::Vector2d(x, y))).squaredNorm();
      ++n;
    }
  return std::sqrt(sum / n);
}

FineParams testParams() {
  FineParams p;
  p.enabled = true;
  p.samples = 4000;
  p.iterations = 300;
  p.pyramidLevels = 2;  // covers the pyramid; the default is 1
  return p;
}

constexpr int kSize = 256;

TEST(FineMI, RecoversAffineUnderInvertedIntensities) {
  const cv::Mat fixed = texture(kSize, 7);
  const Transform w = knownAffine(kSize);
  cv::Mat moving = 255 - warpForward(fixed, w);  // inverted: SSD would be maximal where MI is
  const Transform truth = w.inverse();           // moving px -> fixed px
  const cv::Rect all(0, 0, kSize, kSize);
  const double before = rmsError(Transform::Identity(), truth, all);
  const FineResult r = registerFineMI({fixed, moving, {}}, testParams(), Progress::none());
  const double after = rmsError(r.movingToFixed, truth, all);
  std::printf("inverted: RMS %.3f px -> %.3f px, MI %.4f -> %.4f, %d it, %.3f s\n", before, after, r.miBefore,
              r.miAfter, r.iterations, r.seconds);
  EXPECT_EQ(r.status, StageStatus::Ok) << r.message;
  EXPECT_GT(before, 5.0);
  EXPECT_LT(after, 0.7);
  EXPECT_GT(r.miAfter, r.miBefore);
}

TEST(FineMI, RecoversAffineUnderGamma) {
  const cv::Mat fixed = texture(kSize, 11);
  const Transform w = knownAffine(kSize);
  cv::Mat warped = warpForward(fixed, w), moving;
  warped.convertTo(moving, CV_32F, 1.0 / 255);
  cv::pow(moving, 2.2, moving);  // monotone, non-linear
  const FineResult r = registerFineMI({fixed, moving, {}}, testParams(), Progress::none());
  const double after = rmsError(r.movingToFixed, w.inverse(), cv::Rect(0, 0, kSize, kSize));
  std::printf("gamma: RMS after %.3f px\n", after);
  EXPECT_EQ(r.status, StageStatus::Ok) << r.message;
  EXPECT_LT(after, 0.7);
}

TEST(FineMI, IdentityStaysNearIdentity) {
  const cv::Mat fixed = texture(kSize, 3);
  const FineResult r = registerFineMI({fixed, 255 - fixed, {}}, testParams(), Progress::none());
  const cv::Rect all(0, 0, kSize, kSize);
  const double optimum = rmsError(r.optimum, Transform::Identity(), all);
  const double result = rmsError(r.movingToFixed, Transform::Identity(), all);
  std::printf("identity: optimiser RMS %.3f px, result RMS %.3f px, status %s\n", optimum, result, toString(r.status));
  EXPECT_LT(optimum, 0.2);  // the optimiser itself, before the guard
  EXPECT_LT(result, 0.2);
}

TEST(FineMI, MaskRestrictsSampling) {
  // Left half: the known affine. Right half of the moving ROI: the fixed texture, not moved.
  const cv::Mat fixed = texture(kSize, 5);
  const Transform w = knownAffine(kSize);
  cv::Mat moving = warpForward(fixed, w);
  fixed.colRange(kSize / 2, kSize).copyTo(moving.colRange(kSize / 2, kSize));
  cv::Mat mask = cv::Mat::zeros(kSize, kSize, CV_8U);
  mask.colRange(0, kSize / 2 - 20).setTo(255);  // fixed points whose moving match stays in the left half
  // Judge on the moving left half, whose content comes from the masked fixed region.
  const cv::Rect left(0, 0, kSize / 2 - 24, kSize);
  const FineResult masked = registerFineMI({fixed, moving, mask}, testParams(), Progress::none());
  const FineResult unmasked = registerFineMI({fixed, moving, {}}, testParams(), Progress::none());
  const double withMask = rmsError(masked.movingToFixed, w.inverse(), left);
  const double without = rmsError(unmasked.movingToFixed, w.inverse(), left);
  std::printf("mask: RMS on the left half %.3f px with the mask, %.3f px without\n", withMask, without);
  EXPECT_EQ(masked.status, StageStatus::Ok) << masked.message;
  EXPECT_LT(withMask, 0.7);
  EXPECT_GT(without, 1.0);  // the unmoved right half pulls the unmasked estimate away
}

TEST(FineMI, DeterministicForASeed) {
  const cv::Mat fixed = texture(kSize, 7);
  const cv::Mat moving = 255 - warpForward(fixed, knownAffine(kSize));
  FineParams p = testParams();
  p.iterations = 100;
  p.pyramidLevels = 1;
  const FineResult a = registerFineMI({fixed, moving, {}}, p, Progress::none());
  const FineResult b = registerFineMI({fixed, moving, {}}, p, Progress::none());
  EXPECT_EQ(a.movingToFixed, b.movingToFixed);
  EXPECT_EQ(a.miAfter, b.miAfter);
  p.seed = 2;
  const FineResult c = registerFineMI({fixed, moving, {}}, p, Progress::none());
  EXPECT_NE(a.movingToFixed, c.movingToFixed);  // the seed drives the sampling
}

TEST(FineMI, FlatImageFallsBackToIdentity) {
  const cv::Mat flat(64, 64, CV_8U, cv::Scalar(128));
  const FineResult r = registerFineMI({flat, texture(64, 1), {}}, testParams(), Progress::none());
  EXPECT_EQ(r.status, StageStatus::Fallback);
  EXPECT_EQ(r.movingToFixed, Transform::Identity());
}

TEST(FineMI, DisabledIsSkipped) {
  FineParams p;
  const cv::Mat img = texture(64, 1);
  const FineResult r = registerFineMI({img, img, {}}, p, Progress::none());
  EXPECT_EQ(r.status, StageStatus::Skipped);
  EXPECT_EQ(r.movingToFixed, Transform::Identity());
}

TEST(FineMI, CancelStops) {
  CancelToken token;
  token.cancel();
  Progress progress(nullptr, &token);
  const cv::Mat img = texture(64, 1);
  EXPECT_THROW(registerFineMI({img, img, {}}, testParams(), progress), Cancelled);
}

TEST(FineMI, MisuseThrows) {
  const cv::Mat a = texture(64, 1), b = texture(80, 1);
  EXPECT_THROW(registerFineMI({a, b, {}}, testParams(), Progress::none()), UsageError);
  EXPECT_THROW(registerFineMI({cv::Mat(), a, {}}, testParams(), Progress::none()), UsageError);
}

TEST(FineMI, ParamsValidateAndRoundTrip) {
  EXPECT_TRUE(FineParams{}.validate().empty());
  FineParams bad;
  bad.samples = 10;
  bad.maxStepLength = 0;
  bad.histogramBins = 4;
  const auto problems = bad.validate();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("samples"), std::string::npos);
  EXPECT_NE(problems[1].find("maxStepLength"), std::string::npos);
  EXPECT_NE(problems[2].find("histogramBins"), std::string::npos);
  EXPECT_THROW(paramsFromJson<FineParams>(Json{{"iterations", 0}}, "test.json"), UsageError);
  const FineParams p = paramsFromJson<FineParams>(Json{{"maxStepLength", 10.0}, {"enabled", true}}, "test.json");
  EXPECT_EQ(p.maxStepLength, 10.0);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.samples, FineParams{}.samples);  // missing keys keep defaults
  EXPECT_EQ(p.maxSidePx, 768);
  EXPECT_EQ(Json(p).get<FineParams>().seed, p.seed);
}

// By hand: the default samples x iterations (4000 x 500) on a 512^2 ROI (WSI_FINE_SIZE=n for n^2).
//   wsistack_core_tests --gtest_also_run_disabled_tests --gtest_filter='FineMI.DISABLED_TimingDefault512'
TEST(FineMI, DISABLED_TimingDefault512) {
  const int size = std::getenv("WSI_FINE_SIZE") ? std::atoi(std::getenv("WSI_FINE_SIZE")) : 512;
  const cv::Mat fixed = texture(size, 7);
  const Transform w = knownAffine(size);
  const cv::Mat moving = 255 - warpForward(fixed, w);
  FineParams p;
  p.enabled = true;
  for (const int levels : {1, 2}) {
    p.pyramidLevels = levels;
    const std::clock_t cpu = std::clock();
    const FineResult r = registerFineMI({fixed, moving, {}}, p, Progress::none());
    std::printf("%d^2, %d level(s), %d it x %d samples: %.3f s wall, %.3f s CPU, RMS %.3f px, status %s\n", size,
                levels, r.iterations, p.samples, r.seconds, double(std::clock() - cpu) / CLOCKS_PER_SEC,
                rmsError(r.movingToFixed, w.inverse(), cv::Rect(0, 0, size, size)), toString(r.status));
  }
}

}  // namespace
}  // namespace wsi
