#include "core/lumen/LumenSegmenter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

std::vector<std::string> LumenParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "saturationWeight", saturationWeight, 0.0, 10.0);
  check::range(p, "thresholdOffset", thresholdOffset, -1.0, 1.0);
  check::range(p, "smoothRadiusPx", smoothRadiusPx, 0, 50);
  check::range(p, "minAreaFraction", minAreaFraction, 0.0, 1.0);
  check::range(p, "maxAreaFraction", maxAreaFraction, 0.0, 1.0);
  if (minAreaFraction >= maxAreaFraction) p.push_back("minAreaFraction: must be below maxAreaFraction");
  check::range(p, "maxSeedDistanceFraction", maxSeedDistanceFraction, 0.0, 2.0);
  check::range(p, "minOverlap", minOverlap, 0.0, 1.0);
  return p;
}

namespace {

// Bright and unsaturated = high: luminance/255 − w · saturation, as CV_8U (0..255).
cv::Mat lumenScore(const cv::Mat& rgb, double satWeight) {
  cv::Mat hsv, lum;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  std::vector<cv::Mat> ch;
  cv::split(hsv, ch);
  cv::cvtColor(rgb, lum, cv::COLOR_RGB2GRAY);
  cv::Mat score;
  cv::addWeighted(lum, 1.0, ch[1], -satWeight, 0.0, score, CV_32F);
  score.convertTo(score, CV_8U);  // saturates below 0
  return score;
}

cv::Mat disk(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)); }

cv::Mat fillHoles(const cv::Mat& mask) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  cv::Mat outside = padded(cv::Rect(1, 1, mask.cols, mask.rows)) == 128;
  return ~outside;
}

struct Choice {
  int label = -1;
  std::string how;
};

// The component to keep: most overlap with `previous`, else the one under the seed, else nearest.
Choice chooseComponent(const cv::Mat& labels, const cv::Mat& stats, int n, cv::Point2d seed, const cv::Mat& previous,
                       const LumenParams& p) {
  const double roiArea = double(labels.total()), side = std::max(labels.cols, labels.rows);
  std::vector<bool> ok(size_t(n), false);
  for (int l = 1; l < n; ++l) {
    const double a = stats.at<int>(l, cv::CC_STAT_AREA);
    ok[size_t(l)] = a >= p.minAreaFraction * roiArea && a <= p.maxAreaFraction * roiArea;
  }
  if (!previous.empty() && cv::countNonZero(previous) > 0) {
    std::vector<double> inter(size_t(n), 0);
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x)
        if (previous.at<uchar>(y, x)) inter[size_t(labels.at<int>(y, x))] += 1;
    const double prevArea = cv::countNonZero(previous);
    Choice best;
    double bestIou = p.minOverlap;
    for (int l = 1; l < n; ++l) {
      const double iou = inter[size_t(l)] / (prevArea + stats.at<int>(l, cv::CC_STAT_AREA) - inter[size_t(l)]);
      if (ok[size_t(l)] && iou >= bestIou) bestIou = iou, best = {l, "overlap"};
    }
    if (best.label > 0) return best;
  }
  const cv::Point s(std::clamp(int(std::lround(seed.x)), 0, labels.cols - 1),
                    std::clamp(int(std::lround(seed.y)), 0, labels.rows - 1));
  const int under = labels.at<int>(s);
  if (under > 0 && ok[size_t(under)]) return {under, "seed"};
  Choice best;
  double bestD = p.maxSeedDistanceFraction * side;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l <= 0 || !ok[size_t(l)]) continue;
      const double d = std::hypot(x - seed.x, y - seed.y);
      if (d < bestD) bestD = d, best = {l, "nearest"};
    }
  return best;
}

cv::Point2d centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(-1, -1);
}

}  // namespace

SectionLumen segmentSection(const cv::Mat& rgb, cv::Point2d seed, const cv::Mat& previous, const LumenParams& p) {
  SectionLumen out;
  const cv::Mat score = lumenScore(rgb, p.saturationWeight);
  cv::Mat bright;
  const double otsu = cv::threshold(score, bright, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  out.threshold = std::clamp(otsu + 255.0 * p.thresholdOffset, 0.0, 255.0);
  bright = score > out.threshold;
  cv::morphologyEx(bright, bright, cv::MORPH_OPEN, disk(1));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 4, CV_32S);
  const Choice c = chooseComponent(labels, stats, n, seed, previous, p);
  if (c.label < 0) {
    out.note = "none: no bright component near the seed";
    return out;
  }
  cv::Mat mask = fillHoles(labels == c.label);
  if (p.smoothRadiusPx > 0) {
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, disk(p.smoothRadiusPx));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, disk(p.smoothRadiusPx));
    mask = fillHoles(mask);
  }
  out.mask = mask;
  out.note = c.how;
  return out;
}

namespace {

// Section k of the stack rendered into the frame; empty when the slide cannot be read.
cv::Mat renderSection(const RoiFrame& f, int k) {
  try {
    return renderWarped(*openSlide(f.files[size_t(k)]), f.toRef[size_t(k)], f.downsample, frameRect(f));
  } catch (const IoError&) {
    if (k == f.reference) throw;
    return {};
  }
}

}  // namespace

RegisteredMasks segmentLumen(const RoiFrame& frame, const LumenParams& params, Progress& progress,
                             std::optional<cv::Point2d> seed0, std::vector<std::string>* notes) {
  check::throwIfInvalid(params.validate(), "lumen parameters");
  const cv::Rect& box = frame.roi.box0;
  const cv::Point2d s0 = seed0.value_or(cv::Point2d(box.x + box.width / 2.0, box.y + box.height / 2.0));
  if (!cv::Rect2d(box).contains(s0)) throw UsageError("seed", "the seed lies outside the ROI " + frame.roi.name);
  const cv::Point2d seed((s0.x - box.x) / frame.downsample - 0.5, (s0.y - box.y) / frame.downsample - 0.5);
  RegisteredMasks out = emptyMasks(frame);
  const int n = int(frame.files.size());
  std::vector<std::string> lines(static_cast<size_t>(n));
  int done = 0;
  // Reference first, then outwards: each section from its already segmented neighbour.
  auto run = [&](int k, int neighbour) {
    progress.report("lumen", done++, n, frame.files[size_t(k)]);
    const cv::Mat rgb = renderSection(frame, k);
    if (rgb.empty()) {
      lines[size_t(k)] = "unreadable slide";
      return;
    }
    const cv::Mat prev = neighbour >= 0 ? out.sections[size_t(neighbour)] : cv::Mat();
    const cv::Point2d c = prev.empty() ? cv::Point2d(-1, -1) : centroid(prev);
    const SectionLumen r = segmentSection(rgb, c.x >= 0 ? c : seed, prev, params);
    out.sections[size_t(k)] = r.mask.empty() ? cv::Mat::zeros(rgb.size(), CV_8UC1) : r.mask;
    lines[size_t(k)] = r.note + ", threshold " + std::to_string(int(r.threshold)) + ", area " +
                       std::to_string(r.mask.empty() ? 0 : cv::countNonZero(r.mask)) + " px";
  };
  run(frame.reference, -1);
  for (int k = frame.reference + 1; k < n; ++k) run(k, k - 1);
  for (int k = frame.reference - 1; k >= 0; --k) run(k, k + 1);
  progress.report("lumen", n, n);
  if (notes) *notes = lines;
  return out;
}

}  // namespace wsi
