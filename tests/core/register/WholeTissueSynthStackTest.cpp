// Whole-tissue registration of consecutive sections of a generated stack (core/synth: artefacts,
// debris, stain variation, full-circle rotations) against the generator's ground truth.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/register/WholeTissue.h"
#include "core/synth/StackGenerator.h"

namespace wsi {
namespace {

void runStack(uint64_t seed, int sections, int side, WholeTissueParams params, double* worstPx, double* worstDeg) {
  SynthParams sp = synthPreset("tiny");
  sp.seed = seed;
  sp.sections = sections;
  sp.width = sp.height = side;
  const Json gt = synthGroundTruth(sp);
  const std::string method = std::string(toString(params.segment.method)) + " " +
                             std::to_string(params.search.coarseMaxSide) + "/" +
                             std::to_string(params.search.refineMaxSide);
  const double ds = side / 512.0;
  std::vector<PreparedSlice> slices;
  std::vector<Transform> blockToSection;
  for (int i = 0; i < sections; ++i) {
    cv::Mat rgb = renderSynthRegion(sp, i, cv::Rect(0, 0, side, side)), small;
    cv::resize(rgb, small, cv::Size(), 1 / ds, 1 / ds, cv::INTER_AREA);
    slices.push_back(prepareImage(small, ds, {side, side}, params, Progress::none()));
    blockToSection.push_back(transformFromJson(gt["sections"][i]["block_to_section"], "gt"));
  }
  for (int i = 0; i + 1 < sections; ++i) {
    const WholeTissueResult r = alignWholeTissue(slices[i], slices[i + 1], params, Progress::none());
    const Transform truth = blockToSection[i] * blockToSection[i + 1].inverse();
    const cv::Point2d c(side / 2.0, side / 2.0);
    double err = 0;
    for (cv::Point2d p : {c, c + cv::Point2d(side / 6.0, 0), c - cv::Point2d(0, side / 6.0)})
      err = std::max(err, cv::norm(apply(r.movingToFixed, p) - apply(truth, p)) / ds);
    const double dAngle = std::abs(std::remainder(r.angleDeg - rotationAngle(truth) * 180 / M_PI, 360.0));
    std::printf(
        "  seed %llu %-20s pair %d->%d: truth %+7.1f deg, angle err %.2f deg, err %.2f analysis px, "
        "confidence %.2f, prepare %.0f ms, align %.0f ms\n",
        (unsigned long long)seed, method.c_str(), i + 1, i, rotationAngle(truth) * 180 / M_PI, dAngle, err,
        r.confidence, slices[i + 1].seconds * 1e3, r.seconds * 1e3);
    *worstPx = std::max(*worstPx, err);
    *worstDeg = std::max(*worstDeg, dAngle);
  }
}

// Sections of the real generator differ (vessels move, artefacts), so the tolerance is looser than
// on the warped copies of WholeTissueTest.
TEST(WholeTissueSynthStack, DISABLED_RecoversGeneratedSectionPairs) {
  WholeTissueParams ms, km, fast;
  km.segment.method = SegmentMethod::KMeans;
  fast.search.coarseMaxSide = 128;  // a cheaper search, for comparison
  fast.search.refineMaxSide = 384;
  for (const WholeTissueParams& params : {ms, km, fast}) {
    for (uint64_t seed : {1, 2, 3}) {
      double px = 0, deg = 0;
      runStack(seed, 4, 2048, params, &px, &deg);
      EXPECT_LT(deg, 2.0);
      EXPECT_LT(px, 4.0);
    }
  }
}

}  // namespace
}  // namespace wsi
