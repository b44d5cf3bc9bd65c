#include "core/register/NgfMetric.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi {

namespace {

cv::Mat smoothed(const cv::Mat& image, double sigma) {
  cv::Mat f;
  image.convertTo(f, CV_32F);
  if (sigma > 0) cv::GaussianBlur(f, f, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  return f;
}

void sobel(const cv::Mat& f, cv::Mat& gx, cv::Mat& gy) {
  cv::Sobel(f, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
}

// eta² × the mean squared gradient over the mask.
double epsilon2(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& mask, double eta) {
  const cv::Mat n = gx.mul(gx) + gy.mul(gy);
  return cv::countNonZero(mask) > 0 ? std::max(1e-12, eta * eta * cv::mean(n, mask)[0]) : 1e-12;
}

}  // namespace

void smoothedGradient(const cv::Mat& image, double sigma, cv::Mat& gx, cv::Mat& gy) {
  sobel(smoothed(image, sigma), gx, gy);
}

NgfMetric::NgfMetric(const cv::Mat& fixed, const cv::Mat& fixedMask, const cv::Mat& moving, const cv::Mat& movingMask,
                     double sigma, double eta)
    : m_fixedMask(fixedMask > 0), m_moving(smoothed(moving, sigma)), m_movingMask(movingMask > 0) {
  smoothedGradient(fixed, sigma, m_fgx, m_fgy);
  const double fixedEps2 = epsilon2(m_fgx, m_fgy, m_fixedMask, eta);
  m_fden = m_fgx.mul(m_fgx) + m_fgy.mul(m_fgy) + fixedEps2;
  cv::Mat mgx, mgy;
  sobel(m_moving, mgx, mgy);
  m_movingEps2 = epsilon2(mgx, mgy, m_movingMask, eta);
  m_fixedArea = cv::countNonZero(m_fixedMask);
  m_movingArea = cv::countNonZero(m_movingMask);
}

double NgfMetric::score(const Transform& movingToFixed) const {
  cv::Mat warped, mask, gx, gy;
  const cv::Mat a = toCvAffine(movingToFixed);
  cv::warpAffine(m_moving, warped, a, m_fixedMask.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpAffine(m_movingMask, mask, a, m_fixedMask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  sobel(warped, gx, gy);
  const float eps2 = float(m_movingEps2);
  double sum = 0, n = 0;
  for (int y = 0; y < warped.rows; ++y) {
    const float *ax = m_fgx.ptr<float>(y), *ay = m_fgy.ptr<float>(y), *ad = m_fden.ptr<float>(y);
    const float *bx = gx.ptr<float>(y), *by = gy.ptr<float>(y);
    const uchar *fm = m_fixedMask.ptr<uchar>(y), *mm = mask.ptr<uchar>(y);
    float rowSum = 0;
    int rowN = 0;
    for (int x = 0; x < warped.cols; ++x) {
      const float w = float((fm[x] != 0) & (mm[x] != 0));
      const float d = ax[x] * bx[x] + ay[x] * by[x];
      rowSum += w * d * d / (ad[x] * (bx[x] * bx[x] + by[x] * by[x] + eps2));
      rowN += int(w);
    }
    sum += rowSum, n += rowN;
  }
  if (n <= 0) return 0;
  const double enough = 0.5 * std::min(m_fixedArea, m_movingArea);
  return sum / n * std::min(1.0, n / std::max(1.0, enough));
}

}  // namespace wsi
