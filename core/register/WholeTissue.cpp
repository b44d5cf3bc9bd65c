// Stages 1-2: preparing a slice (preprocess + segment) and the params of the whole-tissue search.
// The search itself is in WholeTissueAlign.cpp.
#include "core/register/WholeTissue.h"

#include <chrono>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/register/WholeTissueCandidates.h"
#include "core/stain/DensityTissueMask.h"

namespace wsi {

std::vector<std::string> WholeTissueSearchParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "coarseAngleStepDeg", coarseAngleStepDeg, 0.0, 45.0, check::Ends::OpenLow);
  check::atLeast(p, "coarseMaxSide", coarseMaxSide, 32);
  // The fine step refines the coarse one, the fine candidates are some of the refined ones.
  check::range(p, "fineAngleStepDeg", fineAngleStepDeg, 0.0, std::max(coarseAngleStepDeg, 0.0), check::Ends::OpenLow);
  check::atLeast(p, "refineCandidates", refineCandidates, 1);
  check::range(p, "fineCandidates", fineCandidates, 1, std::max(refineCandidates, 1));
  check::zeroOrAtLeast(p, "refineMaxSide", refineMaxSide, coarseMaxSide);
  check::range(p, "separationDeg", separationDeg, 0.0, 180.0, check::Ends::Open);
  return p;
}

std::vector<std::string> WholeTissueParams::validate() const {
  std::vector<std::string> p;
  check::atLeast(p, "analysisMaxSide", analysisMaxSide, 64);
  check::nested(p, "preprocess", preprocess.validate());
  check::nested(p, "segment", segment.validate());
  check::nested(p, "search", search.validate());
  check::nested(p, "stain", stain.validate());
  check::nested(p, "refine", refine.validate());
  check::range(p, "featureMinInliers", featureMinInliers, 3, 1000);
  check::range(p, "candidateMaxSide", candidateMaxSide, 32, 1024);
  return p;
}

namespace {

// Where the tissue is busy and where it is smooth, at about 1/128 of the slide: the edge density of
// the optical density (gradient magnitude, smoothed). Stains change the contrast of the edges, not
// where they are dense, and tissue that fills the frame has such structure even without an outline.
void prepareTexture(const cv::Mat& od, const cv::Mat& mask, double downsample, PreparedSlice& s) {
  constexpr double kSide = 256;
  const double r = std::min(1.0, kSide / std::max(od.cols, od.rows));
  cv::Mat small = od, m = mask;
  if (r < 1) {
    cv::resize(od, small, cv::Size(), r, r, cv::INTER_AREA);
    cv::resize(mask, m, small.size(), 0, 0, cv::INTER_AREA);
  }
  m = m > 127;
  const double scale = std::max(small.cols, small.rows) / 128.0;  // the scales below are for 128 px
  cv::Mat gx, gy, mag;
  cv::GaussianBlur(small, small, cv::Size(), scale, scale, cv::BORDER_REPLICATE);
  cv::Sobel(small, gx, CV_32F, 1, 0);
  cv::Sobel(small, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, mag);
  cv::GaussianBlur(mag, mag, cv::Size(), 2 * scale, 2 * scale, cv::BORDER_REPLICATE);
  if (cv::countNonZero(m) == 0) return;
  cv::Scalar mean, sd;
  cv::meanStdDev(mag, mean, sd, m);
  s.texture = cv::Mat::zeros(mag.size(), CV_32F);
  cv::Mat centred = (mag - mean[0]) / std::max(sd[0], 1e-9);
  centred.copyTo(s.texture, m);
  s.textureDownsample = downsample * double(od.cols) / double(small.cols);
}

// The stain image of the analysis image and its tissue mask (optical density). Where the paper's
// preprocessing found the tissue, debris far outside its hull is dropped — unless the hull misses
// most of the dense tissue (the mean threshold fails on tissue that fills the frame).
void prepareStain(const cv::Mat& rgb, const PreprocessResult& pre, const WholeTissueParams& params, PreparedSlice& s) {
  const StainChannel channel = params.stain.channel;
  const bool colour = rgb.channels() == 3;
  cv::Mat rgb3 = rgb;
  if (!colour) cv::cvtColor(rgb, rgb3, cv::COLOR_GRAY2RGB);
  const cv::Mat od = meanOpticalDensity(rgb3);
  cv::Mat mask = densityTissueMask(od);
  if (pre.status == StageStatus::Ok) {
    const int r = int(params.preprocess.diskRadiusPx * std::max(rgb.cols, rgb.rows) / params.preprocess.referenceSide);
    cv::Mat hull;
    cv::dilate(pre.hullMask, hull, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    const cv::Mat inside = mask & hull;
    if (cv::countNonZero(inside) >= 0.8 * cv::countNonZero(mask)) mask = inside;
  }
  s.stainMask = mask;
  if (colour) s.stain = estimateStainBasis(rgb, mask, params.stain);
  if (colour && channel == StainChannel::Hematoxylin) {
    s.stainAmount = hematoxylinAmount(rgb, s.stain);
  } else if (colour && channel == StainChannel::Luminance) {
    cv::Mat grey, grey3;
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    cv::cvtColor(grey, grey3, cv::COLOR_GRAY2RGB);
    s.stainAmount = meanOpticalDensity(grey3);
  } else {
    s.stainAmount = od;
  }
  s.stainGrey = amountToGrey(s.stainAmount);
  if (params.textureSearch) prepareTexture(od, mask, s.downsample, s);
}

}  // namespace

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
  if (params.selection == WholeTissueSelection::Scored) {
    prepareStain(rgb, pre, params, s);
    if (params.featureSearch) s.features = describeSlice(s.stainGrey, s.stainMask);
    // The stain path needs no outline: a slide without one is still usable.
    if (pre.status == StageStatus::Failed && cv::countNonZero(s.stainMask) > 0) s.status = StageStatus::Ok;
  }
  if (pre.status == StageStatus::Ok) {
    s.cleanedRgb = pre.cleanedRgb;
    s.tissueMask = pre.tissueMask;
    cv::Mat grey, darkness;
    if (s.cleanedRgb.channels() == 3) cv::cvtColor(s.cleanedRgb, grey, cv::COLOR_RGB2GRAY);
    else grey = s.cleanedRgb;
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
