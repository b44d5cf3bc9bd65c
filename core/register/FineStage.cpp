#include "core/register/FineStage.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/Validate.h"
#include "core/register/RoiCost.h"
#include "core/register/RoiFeatures.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

namespace {

// The regional stage's cost (without its distance penalty) of the moving ROI at identity and under
// the fine result, on the stain images of the two renders.
void judgeByStain(const cv::Mat& fixedRgb, const cv::Mat& movingRgb, const FineGate& gate, const FineParams& params,
                  FineResult& r) {
  const RegionalParams& rp = *gate.regional;
  const RoiCost cost(stainRoi(fixedRgb, rp, gate.fixedStain), stainRoi(movingRgb, rp, gate.movingStain), rp);
  r.stainCostBefore = cost.imageCost(Transform::Identity());
  r.stainCostAfter = cost.imageCost(r.movingToFixed);
  const std::string channel = toString(rp.channel);
  const bool similarity = rp.cost == RegionalCost::Mi || rp.cost == RegionalCost::Ngf;  // cost = −similarity
  if (!std::isfinite(r.stainCostBefore) || !std::isfinite(r.stainCostAfter)) {
    r.message = "the " + channel + " cost could not be measured (too little tissue in common): regional estimate kept";
  } else if (similarity && -r.stainCostBefore < params.stainGateMinSimilarity) {
    r.message = "the " + channel + " images share too little structure to judge the result by (similarity " +
                check::num(-r.stainCostBefore) + " < " + check::num(params.stainGateMinSimilarity) +
                "): regional estimate kept";
  } else if (r.stainCostAfter > r.stainCostBefore + params.stainGateTolerance * std::abs(r.stainCostBefore)) {
    r.message = "the " + channel + " cost got worse (" + check::num(r.stainCostBefore) + " -> " +
                check::num(r.stainCostAfter) + "): regional estimate kept";
  } else {
    return;
  }
  r.status = StageStatus::Fallback;
  r.movingToFixed = Transform::Identity();
}

}  // namespace

FineResult runFineStage(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& movingToRef, const cv::Rect& roi0, const FineParams& params,
                        Progress& progress, const FineGate& gate) {
  FineResult skipped;
  skipped.status = StageStatus::Skipped;
  if (!params.enabled) return skipped;
  const cv::Rect2d roi(roi0);
  const int side = std::max(roi0.width, roi0.height);
  const double ds = params.maxSidePx > 0 && side > params.maxSidePx ? double(side) / params.maxSidePx : 1.0;
  FineInput in;
  const cv::Mat f = renderWarped(fixed, fixedToRef, ds, roi);
  in.fixedGrey = luminance(f);
  const cv::Mat m = renderWarped(moving, movingToRef, ds, roi);
  in.movingGrey = luminance(m);
  in.fixedMask = in.fixedGrey < 250.f;  // exclude what lies outside the fixed slice
  FineResult r = registerFineMI(in, params, progress);
  r.downsample = ds;
  if (params.stainGate && gate.regional && r.status == StageStatus::Ok) {
    const auto start = std::chrono::steady_clock::now();
    judgeByStain(f, m, gate, params, r);
    r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return r;
}

Transform fineToLevel0(const FineResult& fine, const cv::Rect& roi0) {
  // ROI-local px at `downsample` -> level-0 px (Transform.h: pixel centres).
  return rigid(0, roi0.x, roi0.y) * levelToLevel0(fine.movingToFixed, fine.downsample) * rigid(0, -roi0.x, -roi0.y);
}

}  // namespace wsi
