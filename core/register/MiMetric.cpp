#include "core/register/MiMetric.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace wsi {

namespace {

// The p-th percentile of `f` over `mask` (by sorting a strided sample).
double percentileOver(const cv::Mat& f, const cv::Mat& mask, double p) {
  std::vector<float> v;
  const size_t stride = std::max<size_t>(1, f.total() / 50000);
  for (size_t i = 0; i < f.total(); i += stride)
    if (mask.data[i]) v.push_back(f.ptr<float>()[i]);
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(p / 100.0 * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

// Values mapped to [0, bins − 1] between the 1st and 99th percentile over the mask.
cv::Mat toBins(const cv::Mat& image, const cv::Mat& mask, double sigma, int bins) {
  cv::Mat f;
  image.convertTo(f, CV_32F);
  if (!f.isContinuous()) f = f.clone();
  if (sigma > 0) cv::GaussianBlur(f, f, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  const cv::Mat m = mask.isContinuous() ? mask : mask.clone();
  const double lo = percentileOver(f, m, 1), hi = percentileOver(f, m, 99);
  const double scale = hi > lo ? (bins - 1) / (hi - lo) : 0;
  cv::Mat out;
  f.convertTo(out, CV_32F, scale, -lo * scale);
  cv::min(cv::max(out, 0.0), double(bins - 1) - 1e-3, out);
  return out;
}

}  // namespace

MiMetric::MiMetric(const cv::Mat& fixed, const cv::Mat& fixedMask, const cv::Mat& moving, const cv::Mat& movingMask,
                   double sigma, int bins)
    : m_bins(std::clamp(bins, 4, 256)), m_fixedMask(fixedMask > 0), m_movingMask(movingMask > 0) {
  toBins(fixed, m_fixedMask, sigma, m_bins).convertTo(m_fixedBin, CV_8U);  // rounds to the nearest bin
  m_moving = toBins(moving, m_movingMask, sigma, m_bins);
  m_fixedArea = cv::countNonZero(m_fixedMask);
  m_movingArea = cv::countNonZero(m_movingMask);
}

double MiMetric::score(const Transform& movingToFixed) const {
  cv::Mat warped, mask;
  const cv::Mat a = toCvAffine(movingToFixed);
  const cv::Size size = m_fixedMask.size();
  cv::warpAffine(m_moving, warped, a, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpAffine(m_movingMask, mask, a, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  const int nb = m_bins;
  std::vector<double> joint(size_t(nb * nb), 0.0);
  double n = 0;
  for (int y = 0; y < size.height; ++y) {
    const uchar *fb = m_fixedBin.ptr<uchar>(y), *fm = m_fixedMask.ptr<uchar>(y), *mm = mask.ptr<uchar>(y);
    const float* mv = warped.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      if (!fm[x] || !mm[x]) continue;
      const int k = int(mv[x]);
      const double frac = mv[x] - k;
      double* row = &joint[size_t(fb[x]) * size_t(nb)];
      row[k] += 1 - frac;
      row[k + 1] += frac;
      n += 1;
    }
  }
  if (n < 16) return 0;
  std::vector<double> pa(size_t(nb), 0), pb(size_t(nb), 0);
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j) pa[size_t(i)] += joint[size_t(i * nb + j)], pb[size_t(j)] += joint[size_t(i * nb + j)];
  double mi = 0;
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < nb; ++j) {
      const double p = joint[size_t(i * nb + j)];
      if (p > 0) mi += p * std::log(p * n / (pa[size_t(i)] * pb[size_t(j)]));
    }
  mi /= n;
  const double enough = 0.5 * std::min(m_fixedArea, m_movingArea);
  return std::max(0.0, mi) * std::min(1.0, n / std::max(1.0, enough));
}

}  // namespace wsi
