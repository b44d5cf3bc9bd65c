// Stages 1-2: preparing a slice (preprocess + segment) and the params of the whole-tissue search.
// The search itself is in WholeTissueAlign.cpp.
#include "core/register/WholeTissue.h"

#include <chrono>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

using check::num;

namespace {
void prefixed(std::vector<std::string>& out, const std::string& prefix, const std::vector<std::string>& in) {
  for (const auto& s : in) out.push_back(prefix + s);
}
}  // namespace

std::vector<std::string> WholeTissueSearchParams::validate() const {
  std::vector<std::string> p;
  if (!(coarseAngleStepDeg > 0 && coarseAngleStepDeg <= 45))
    p.push_back("coarseAngleStepDeg: must be in (0, 45], got " + num(coarseAngleStepDeg));
  if (coarseMaxSide < 32) p.push_back("coarseMaxSide: must be >= 32, got " + num(coarseMaxSide));
  if (!(fineAngleStepDeg > 0 && fineAngleStepDeg <= coarseAngleStepDeg))
    p.push_back("fineAngleStepDeg: must be in (0, coarseAngleStepDeg], got " + num(fineAngleStepDeg));
  if (refineCandidates < 1) p.push_back("refineCandidates: must be >= 1, got " + num(refineCandidates));
  if (fineCandidates < 1 || fineCandidates > refineCandidates)
    p.push_back("fineCandidates: must be in [1, refineCandidates], got " + num(fineCandidates));
  if (refineMaxSide != 0 && refineMaxSide < coarseMaxSide)
    p.push_back("refineMaxSide: must be 0 or >= coarseMaxSide, got " + num(refineMaxSide));
  if (!(separationDeg > 0 && separationDeg < 180))
    p.push_back("separationDeg: must be in (0, 180), got " + num(separationDeg));
  return p;
}

std::vector<std::string> WholeTissueParams::validate() const {
  std::vector<std::string> p;
  if (analysisMaxSide < 64) p.push_back("analysisMaxSide: must be >= 64, got " + num(analysisMaxSide));
  prefixed(p, "preprocess.", preprocess.validate());
  prefixed(p, "segment.", segment.validate());
  prefixed(p, "search.", search.validate());
  return p;
}

PreparedSlice prepareImage(const cv::Mat& rgb, double downsample, cv::Size level0Size, const WholeTissueParams& params,
                           Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> problems = params.validate();
  if (!problems.empty()) throw UsageError("whole-tissue", problems.front());
  if (!(downsample > 0)) throw UsageError("whole-tissue", "downsample must be > 0");
  PreparedSlice s;
  s.downsample = downsample;
  s.level0Size = level0Size;
  progress.check();
  PreprocessResult pre = preprocessTissue(rgb, params.preprocess);
  s.status = pre.status;
  s.message = pre.message;
  if (pre.status == StageStatus::Ok) {
    s.cleanedRgb = pre.cleanedRgb;
    s.tissueMask = pre.tissueMask;
    cv::Mat grey, darkness;
    if (s.cleanedRgb.channels() == 3)
      cv::cvtColor(s.cleanedRgb, grey, cv::COLOR_RGB2GRAY);
    else
      grey = s.cleanedRgb;
    grey.convertTo(darkness, CV_32F, -1.0, 255.0);
    progress.check();
    s.segmented = segmentTissue(darkness, s.tissueMask, params.segment, progress).segmented;
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

PreparedSlice prepareSlice(const SlideSource& slide, const WholeTissueParams& params, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  double ds = 1.0;
  const cv::Mat rgb = slide.thumbnail(params.analysisMaxSide, &ds);
  PreparedSlice s = prepareImage(rgb, ds, slide.levelSize(0), params, progress);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace wsi
