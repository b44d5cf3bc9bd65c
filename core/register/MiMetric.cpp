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
                   double sigma, int maxSamples, int bins)
    : m_bins(std::clamp(bins, 4, 256)) {
  const cv::Mat fm = fixedMask > 0, mm = movingMask > 0;
  cv::Mat fixedBin;
  toBins(fixed, fm, sigma, m_bins).convertTo(fixedBin, CV_8U);  // rounds to the nearest bin
  // A regular grid of every s-th pixel in x and y, s the smallest stride that keeps at most
  // maxSamples of the fixed mask's pixels (elastix samples its MI the same way, at random).
  const double inside = cv::countNonZero(fm);
  const int s = maxSamples > 0 ? std::max(1, int(std::ceil(std::sqrt(inside / maxSamples)))) : 1;
  for (int y = s / 2; y < fm.rows; y += s) {
    const uchar *m = fm.ptr<uchar>(y), *b = fixedBin.ptr<uchar>(y);
    for (int x = s / 2; x < fm.cols; x += s)
      if (m[x]) m_samples.push_back({float(x), float(y), b[x]});
  }
  // One px of zeros around the moving image and mask: a sample whose nearest moving pixel is inside
  // the mask then always has its four bilinear neighbours inside the padded arrays.
  cv::copyMakeBorder(toBins(moving, mm, sigma, m_bins), m_moving, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::copyMakeBorder(mm, m_movingMask, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  m_fixedArea = double(m_samples.size());
  m_movingArea = cv::countNonZero(mm) / double(s * s);  // in samples, as m_fixedArea
}

// Hand-written rather than cv::warpAffine of the image and the mask: only the fixed tissue pixels are
// visited, and the moving position of each is one affine map (warpAffine resamples the whole frame
// twice, at 1/32 px).
double MiMetric::score(const Transform& movingToFixed) const {
  const Transform inv = movingToFixed.inverse();                         // fixed px -> moving px
  const double a00 = inv(0, 0), a01 = inv(0, 1), a02 = inv(0, 2) + 1.0;  // + 1: the padding
  const double a10 = inv(1, 0), a11 = inv(1, 1), a12 = inv(1, 2) + 1.0;
  const int nb = m_bins;
  const int cols = m_moving.cols, rows = m_moving.rows;
  const size_t step = m_moving.step1(), maskStep = m_movingMask.step1();
  const float* mv = m_moving.ptr<float>();
  const uchar* mm = m_movingMask.ptr<uchar>();
  std::vector<double> joint(size_t(nb * nb), 0.0);
  double n = 0;
  for (const Sample& s : m_samples) {
    const double x = a00 * s.x + a01 * s.y + a02, y = a10 * s.x + a11 * s.y + a12;
    // The nearest pixel must lie inside the unpadded frame; x, y >= 0.5 there, so int() is floor().
    if (!(x >= 0.5 && y >= 0.5 && x < cols - 1.5 && y < rows - 1.5)) continue;
    if (!mm[size_t(y + 0.5) * maskStep + size_t(x + 0.5)]) continue;
    const int x0 = int(x), y0 = int(y);
    const double fx = x - x0, fy = y - y0;
    const float* p = mv + size_t(y0) * step + size_t(x0);
    const double top = p[0] + fx * (p[1] - p[0]), bottom = p[step] + fx * (p[step + 1] - p[step]);
    const double v = top + fy * (bottom - top);
    const int k = std::min(int(v), nb - 2);
    const double frac = v - k;
    double* row = &joint[size_t(s.bin) * size_t(nb)];
    row[k] += 1 - frac;
    row[k + 1] += frac;
    n += 1;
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
