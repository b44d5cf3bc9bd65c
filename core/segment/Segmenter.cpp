#include "core/segment/Segmenter.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <numeric>

#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> SegmentParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "phases", phases, 2, 16);
  check::range(p, "levels", levels, 1, 8);
  check::atLeast(p, "mu", mu, 0.0);
  check::atLeast(p, "temperature", temperature, 0.0);
  check::range(p, "cooling", cooling, 0.0, 1.0, check::Ends::OpenLow);
  check::atLeast(p, "sweeps", sweeps, 1);
  check::atLeast(p, "minSweeps", minSweeps, 0);
  check::among(p, "neighbours", neighbours, {4, 8});
  check::atLeast(p, "kmeansSamples", kmeansSamples, 100);
  return p;
}

namespace {

void checkInput(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params) {
  if (darkness.empty() || darkness.type() != CV_32FC1)
    throw UsageError("segment", "expected a non-empty CV_32F darkness image");
  if (mask.size() != darkness.size() || mask.type() != CV_8UC1)
    throw UsageError("segment", "the mask must be CV_8U and the size of the image");
  const std::vector<std::string> problems = params.validate();
  if (!problems.empty()) throw UsageError("segment", problems.front());
}

}  // namespace

void finishSegmentation(const cv::Mat& darkness, const cv::Mat& mask, SegmentResult& r, int phases) {
  std::vector<double> sum(phases, 0.0);
  std::vector<long> count(phases, 0);
  for (int y = 0; y < darkness.rows; ++y) {
    const float* d = darkness.ptr<float>(y);
    const uint8_t* l = r.labels.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < darkness.cols; ++x)
      if (m[x] && l[x] < phases) sum[l[x]] += d[x], ++count[l[x]];
  }
  std::vector<int> order(phases);
  std::iota(order.begin(), order.end(), 0);
  auto meanOf = [&](int k) { return count[k] ? sum[k] / count[k] : std::numeric_limits<double>::infinity(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return meanOf(a) < meanOf(b); });
  std::vector<uint8_t> rank(256, 255);
  r.means.assign(phases, 0.0);
  for (int i = 0; i < phases; ++i) {
    rank[order[i]] = uint8_t(i);
    r.means[i] = count[order[i]] ? meanOf(order[i]) : 0.0;
  }
  r.segmented = cv::Mat::zeros(darkness.size(), CV_32F);
  for (int y = 0; y < darkness.rows; ++y) {
    uint8_t* l = r.labels.ptr<uint8_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    float* s = r.segmented.ptr<float>(y);
    for (int x = 0; x < darkness.cols; ++x) {
      l[x] = m[x] ? rank[l[x]] : 255;
      if (l[x] != 255) s[x] = float(r.means[l[x]]);
    }
  }
}

SegmentResult segmentTissue(const cv::Mat& darkness, const cv::Mat& mask, const SegmentParams& params,
                            Progress& progress) {
  checkInput(darkness, mask, params);
  if (cv::countNonZero(mask) == 0) {
    SegmentResult r;
    r.segmented = cv::Mat::zeros(darkness.size(), CV_32F);
    r.labels = cv::Mat(darkness.size(), CV_8U, cv::Scalar(255));
    r.means.assign(params.phases, 0.0);
    return r;
  }
  if (params.method == SegmentMethod::KMeans) return segmentKMeans(darkness, mask, params);
  return segmentMumfordShah(darkness, mask, params, progress);
}

}  // namespace wsi
