#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/io/SlideFactory.h"
#include "core/register/FineStage.h"
#include "core/stain/StainSeparation.h"
#include "tests/core/common/TestPng.h"
#include "tests/core/register/TexturedTissue.h"

namespace wsi {
namespace {

using test::writePng;

// Largest distance between two transforms over the corners of `box`.
double cornerGap(const Transform& a, const Transform& b, const cv::Rect& box) {
  double worst = 0;
  for (const cv::Point2d c : {cv::Point2d(box.x, box.y), cv::Point2d(box.x + box.width, box.y),
                              cv::Point2d(box.x, box.y + box.height), cv::Point2d(box.br())})
    worst = std::max(worst, cv::norm(apply(a, c) - apply(b, c)));
  return worst;
}

// The fine stage recovers a small affine motion in level-0 px, whether it works on the ROI at level 0
// or on the ROI rendered smaller (FineParams::maxSidePx): the ROI-local result is scaled back on
// pixel centres (fineToLevel0).
TEST(FineStage, RecoversAnAffineMotionAtLevel0AndOnASmallerRoi) {
  const cv::Size size(1100, 1000);
  const cv::Mat fixed = test::texturedImage(size, 7);
  // Section point p shows the fixed content at p' = motion(p): 1.2° turn, 1.5 % stretch, a shift.
  Transform motion = rigidAbout(0.021, 550, 500, 3.0, -2.0);
  motion.topLeftCorner<2, 2>() *= Eigen::Vector2d(1.015, 1.0).asDiagonal();
  cv::Mat moving;
  cv::warpAffine(fixed, moving, toCvAffine(motion), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar::all(255));
  const SlidePtr f = openSlide(writePng(fixed, "fine-fixed.png")), m = openSlide(writePng(moving, "fine-moving.png"));
  const cv::Rect roi(160, 130, 780, 740);
  FineParams p;
  p.enabled = true;
  p.iterations = 600;
  p.samples = 4000;
  for (const int maxSide : {0, 256}) {
    p.maxSidePx = maxSide;
    const FineResult r = runFineStage(*f, identity(), *m, identity(), roi, p, Progress::none());
    ASSERT_EQ(r.status, StageStatus::Ok) << r.message;
    EXPECT_NEAR(r.downsample, maxSide == 0 ? 1.0 : 780.0 / 256, 1e-9);
    const Transform found = fineToLevel0(r, roi);
    const double gap = cornerGap(found, motion, roi), before = cornerGap(identity(), motion, roi);
    std::cerr << "maxSidePx " << maxSide << ": corner gap " << gap << " px (identity " << before << ")\n";
    EXPECT_GT(before, 8);
    EXPECT_LT(gap, maxSide == 0 ? 0.5 : 1.0);
  }
}

// An RGB section whose optical density is Σ amount_k · stain_k (Beer–Lambert, as StainSeparation
// inverts it).
cv::Mat stained(const std::vector<std::pair<cv::Mat, cv::Vec3d>>& parts) {
  const cv::Size size = parts.front().first.size();
  cv::Mat rgb(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      cv::Vec3d od(0, 0, 0);
      for (const auto& [amount, stain] : parts) od += double(amount.at<float>(y, x)) * stain;
      cv::Vec3b& px = rgb.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(256.0 * std::pow(10.0, -od[c]) - 1.0);
    }
  return rgb;
}

// The stain gate: a fine result is kept only when the regional stage's stain cost (hematoxylin MI
// over tissue) improves too. Here the moving section's hematoxylin is aligned with the fixed one's,
// and a strong eosin copy of the same structures lies 5 px off: the luminance MI follows the eosin,
// the hematoxylin says the regional estimate was right.
TEST(FineStage, TheStainGateKeepsOnlyResultsThatLowerTheStainCost) {
  const cv::Size size(700, 640);
  const cv::Mat amount = meanOpticalDensity(test::texturedImage(size, 11));
  cv::Mat shifted;
  cv::warpAffine(amount, shifted, toCvAffine(rigid(0, 5.0, 3.0)), size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const StainVectors v;
  const cv::Mat fixed = stained({{amount, v.hematoxylin}});
  const cv::Mat moving = stained({{0.35 * amount, v.hematoxylin}, {1.2 * shifted, v.eosin}});
  const SlidePtr f = openSlide(writePng(fixed, "gate-fixed.png")), m = openSlide(writePng(moving, "gate-moving.png"));
  const cv::Rect roi(100, 90, 500, 460);
  FineParams p;
  p.enabled = true;
  const RegionalParams regional;
  const FineGate gate{&regional, {}, {}};
  const cv::Point2d centre(350, 320);

  p.stainGate = false;
  const FineResult free = runFineStage(*f, identity(), *m, identity(), roi, p, Progress::none(), gate);
  ASSERT_EQ(free.status, StageStatus::Ok) << free.message;
  EXPECT_GT(cv::norm(apply(fineToLevel0(free, roi), centre) - centre), 3.0) << "the luminance MI follows the eosin";
  EXPECT_TRUE(std::isnan(free.stainCostBefore));

  p.stainGate = true;
  const FineResult gated = runFineStage(*f, identity(), *m, identity(), roi, p, Progress::none(), gate);
  EXPECT_EQ(gated.status, StageStatus::Fallback);
  EXPECT_GT(gated.stainCostAfter, gated.stainCostBefore + p.stainGateTolerance * std::abs(gated.stainCostBefore));
  EXPECT_NE(gated.message.find("hematoxylin cost got worse"), std::string::npos) << gated.message;
  EXPECT_TRUE(gated.movingToFixed.isApprox(Transform::Identity()));

  // Where the stains agree, the gate keeps the result: the true motion of the first test, in
  // hematoxylin on both sections.
  Transform motion = rigidAbout(0.021, 350, 320, 3.0, -2.0);
  motion.topLeftCorner<2, 2>() *= Eigen::Vector2d(1.015, 1.0).asDiagonal();
  cv::Mat moved;
  cv::warpAffine(amount, moved, toCvAffine(motion), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  const SlidePtr m2 = openSlide(writePng(stained({{moved, v.hematoxylin}}), "gate-moved.png"));
  const FineResult kept = runFineStage(*f, identity(), *m2, identity(), roi, p, Progress::none(), gate);
  ASSERT_EQ(kept.status, StageStatus::Ok) << kept.message;
  EXPECT_LT(kept.stainCostAfter, kept.stainCostBefore);
  EXPECT_LT(cornerGap(fineToLevel0(kept, roi), motion, roi), 1.0);
  EXPECT_GT(-kept.stainCostBefore, p.stainGateMinSimilarity);

  // Images that share less structure than the gate needs to judge by: the result is not kept.
  p.stainGateMinSimilarity = -kept.stainCostBefore + 0.01;
  const FineResult unjudged = runFineStage(*f, identity(), *m2, identity(), roi, p, Progress::none(), gate);
  EXPECT_EQ(unjudged.status, StageStatus::Fallback);
  EXPECT_NE(unjudged.message.find("share too little structure"), std::string::npos) << unjudged.message;
}

}  // namespace
}  // namespace wsi
