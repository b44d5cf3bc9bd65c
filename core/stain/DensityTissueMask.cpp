#include "core/stain/DensityTissueMask.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/preprocess/TissuePreprocessor.h"

namespace wsi {

namespace {

// Otsu's threshold and the given percentile of a CV_32F image, by a 1024-bin histogram over [0, max].
void histogramStats(const cv::Mat& f, double percentile, double& otsu, double& pct) {
  double maxVal = 0;
  cv::minMaxLoc(f, nullptr, &maxVal);
  maxVal = std::max(maxVal, 1e-3);
  constexpr int bins = 1024;
  std::vector<double> h(bins, 0);
  for (int y = 0; y < f.rows; ++y) {
    const float* p = f.ptr<float>(y);
    for (int x = 0; x < f.cols; ++x) h[size_t(std::clamp(int(p[x] / maxVal * (bins - 1)), 0, bins - 1))] += 1;
  }
  const double total = double(f.total());
  double cum = 0, sumAll = 0;
  for (int i = 0; i < bins; ++i) sumAll += i * h[size_t(i)];
  pct = maxVal;
  bool pctSet = false;
  double w0 = 0, sum0 = 0, best = -1;
  otsu = 0;
  for (int i = 0; i < bins; ++i) {
    cum += h[size_t(i)];
    if (!pctSet && cum >= percentile / 100.0 * total) pct = (i + 0.5) / (bins - 1) * maxVal, pctSet = true;
    w0 += h[size_t(i)], sum0 += i * h[size_t(i)];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double m0 = sum0 / w0, m1 = (sumAll - sum0) / w1, between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) best = between, otsu = (i + 0.5) / (bins - 1) * maxVal;
  }
}

}  // namespace

cv::Mat densityTissueMask(const cv::Mat& meanOd, const DensityTissueParams& p) {
  CV_Assert(meanOd.type() == CV_32F);
  const double scale = std::max(meanOd.cols, meanOd.rows) / 1024.0;
  cv::Mat smooth;
  const double sigma = std::max(0.5, p.smoothPx * scale);
  cv::GaussianBlur(meanOd, smooth, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  double otsu = 0, glass = 0;
  histogramStats(smooth, 2.0, otsu, glass);
  const double t = std::clamp(otsu, glass + p.minContrast, glass + p.maxContrast);
  cv::Mat mask = closeWithDisk(smooth > t, p.closeRadiusPx * scale);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const double minArea = p.minAreaFraction * double(mask.total());
  cv::Mat keep(1, n, CV_8U, cv::Scalar(0));
  for (int i = 1; i < n; ++i) keep.at<uchar>(i) = stats.at<int>(i, cv::CC_STAT_AREA) >= minArea ? 255 : 0;
  cv::Mat out(mask.size(), CV_8U);
  for (int y = 0; y < out.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < out.cols; ++x) o[x] = keep.at<uchar>(l[x]);
  }
  return out;
}

}  // namespace wsi
