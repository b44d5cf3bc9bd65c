#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/io/SlideFactory.h"
#include "core/register/FineStage.h"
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

}  // namespace
}  // namespace wsi
