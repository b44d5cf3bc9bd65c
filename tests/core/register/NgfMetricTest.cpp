#include "core/register/NgfMetric.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/register/PoseRefine.h"

namespace wsi {
namespace {

// A textured blob: smooth noise inside a disc, 0 outside.
cv::Mat texturedDisc(cv::Size size, double radius, unsigned seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 1);
  cv::GaussianBlur(noise, noise, cv::Size(), 3);
  cv::Mat disc = cv::Mat::zeros(size, CV_8U);
  cv::circle(disc, cv::Point(size.width / 2, size.height / 2), int(radius), cv::Scalar(255), cv::FILLED);
  cv::Mat out = cv::Mat::zeros(size, CV_32F);
  noise.copyTo(out, disc);
  return out;
}

cv::Mat warp(const cv::Mat& img, const Transform& t) {
  cv::Mat out;
  cv::warpAffine(img, out, toCvAffine(t), img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

TEST(NgfMetric, PeaksAtTheTrueTransformAndIgnoresContrast) {
  const cv::Mat fixed = texturedDisc({200, 180}, 70, 1);
  const Transform truth = rigidAbout(0.2, 100, 90, 6, -4);  // moving -> fixed
  const cv::Mat moving = warp(fixed, truth.inverse());
  const cv::Mat restained = 3.0 - 2.0 * moving;  // a different stain: other contrast, inverted
  const cv::Mat fm = fixed > 0, mm = moving > 0;
  const NgfMetric same(fixed, fm, moving, mm, 1.0), other(fixed, fm, restained, mm, 1.0);
  const double atTruth = other.score(truth);
  EXPECT_NEAR(atTruth, same.score(truth), 0.02 * atTruth);
  EXPECT_LT(other.score(rigidAbout(0.2, 100, 90, 10, -4)), 0.7 * atTruth);
  EXPECT_LT(other.score(rigidAbout(0.23, 100, 90, 6, -4)), 0.95 * atTruth);
  EXPECT_LT(other.score(Transform::Identity()), 0.6 * atTruth);
  EXPECT_LT(other.score(rigidAbout(0.2 + CV_PI, 100, 90, 6, -4)), 0.6 * atTruth);
}

TEST(NgfMetric, NoOverlapScoresZero) {
  const cv::Mat a = texturedDisc({100, 100}, 30, 2);
  const NgfMetric m(a, a > 0, a, a > 0, 1.0);
  EXPECT_EQ(m.score(rigid(0, 500, 0)), 0.0);
}

TEST(NgfRefine, RecoversARigidPoseFromANearbyStart) {
  const cv::Mat fixed = texturedDisc({400, 360}, 150, 3);
  const Transform truth = rigidAbout(0.12, 200, 180, 9, 5);
  const cv::Mat moving = warp(fixed, truth.inverse());
  PoseRefineParams p;
  p.maxSide = 400;
  const PosePyramid pf = makePosePyramid(fixed, fixed > 0, 1.0, p), pm = makePosePyramid(moving, moving > 0, 1.0, p);
  const PosePairScorer scorer(pf, pm, p);
  ASSERT_EQ(scorer.levels(), 3);
  Progress progress;
  ScoredPose pose{rigidAbout(0.05, 200, 180, 3, 0), 0};
  for (int l = scorer.levels() - 1; l >= 0; --l)
    pose = scorer.refine(l, pose.movingToFixed, PoseModel::Rigid, progress);
  const cv::Point2d c(200, 180), corner(80, 60);
  EXPECT_LT(cv::norm(apply(pose.movingToFixed, c) - apply(truth, c)), 0.5);
  EXPECT_LT(cv::norm(apply(pose.movingToFixed, corner) - apply(truth, corner)), 0.8);
  EXPECT_GT(pose.score, 0.97 * scorer.score(0, truth));
}

}  // namespace
}  // namespace wsi
