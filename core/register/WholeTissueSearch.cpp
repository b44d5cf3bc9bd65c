#include "core/register/WholeTissueSearch.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi {

namespace {

// Vertex of the parabola through (-1, a), (0, b), (1, c), clamped to [-0.5, 0.5]; `gain` receives
// how much higher the parabola is at its vertex than b.
double parabolaPeak(double a, double b, double c, double* gain) {
  const double den = a - 2 * b + c;
  *gain = 0;
  if (den > -1e-12) return 0;  // not a maximum
  const double off = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  *gain = 0.25 * (c - a) * off;
  return off;
}

// Rotation about the centre of `from` into the centre of a square canvas of side `side`.
Transform canvasTransform(double angle, cv::Size from, int side) {
  const double cc = (side - 1) / 2.0;
  return translate(cc, cc) * rigid(angle, 0, 0) * translate(-(from.width - 1) / 2.0, -(from.height - 1) / 2.0);
}

}  // namespace

RotationCorrelator::RotationCorrelator(const cv::Mat& fixed, const cv::Mat& moving)
    : m_moving(moving), m_fixedSize(fixed.size()) {
  m_canvas = int(std::ceil(std::hypot(moving.cols, moving.rows))) + 2;
  m_dftSize = {cv::getOptimalDFTSize(fixed.cols + m_canvas - 1), cv::getOptimalDFTSize(fixed.rows + m_canvas - 1)};
  cv::Mat padded = cv::Mat::zeros(m_dftSize, CV_32F);
  fixed.copyTo(padded(cv::Rect(0, 0, fixed.cols, fixed.rows)));
  cv::dft(padded, m_fixedSpectrum, 0, fixed.rows);
  m_sumFixed2 = fixed.dot(fixed);
}

RotationCorrelator::Score RotationCorrelator::evaluate(double angleRad) const {
  cv::Mat padded = cv::Mat::zeros(m_dftSize, CV_32F);
  cv::Mat canvas = padded(cv::Rect(0, 0, m_canvas, m_canvas));
  cv::warpAffine(m_moving, canvas, toCvAffine(canvasTransform(angleRad, m_moving.size(), m_canvas)), canvas.size(),
                 cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  const double sumMoving2 = canvas.dot(canvas);
  cv::Mat spectrum, corr;
  cv::dft(padded, spectrum, 0, m_canvas);
  cv::mulSpectrums(m_fixedSpectrum, spectrum, spectrum, 0, true);
  cv::dft(spectrum, corr, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);

  double maxVal = 0;
  cv::Point peak;
  cv::minMaxLoc(corr, nullptr, &maxVal, nullptr, &peak);
  const int w = corr.cols, h = corr.rows;
  auto at = [&](int x, int y) { return double(corr.at<float>((y + h) % h, (x + w) % w)); };
  double gainX = 0, gainY = 0;
  const double fx = parabolaPeak(at(peak.x - 1, peak.y), maxVal, at(peak.x + 1, peak.y), &gainX);
  const double fy = parabolaPeak(at(peak.x, peak.y - 1), maxVal, at(peak.x, peak.y + 1), &gainY);
  maxVal += gainX + gainY;  // the correlation at the sub-pixel peak: a smooth cost across angles
  // Index i holds the shift t = i for i < fixed size and t = i - dftSize for the wrapped negatives.
  const double tx = (peak.x >= m_fixedSize.width ? peak.x - w : peak.x) + fx;
  const double ty = (peak.y >= m_fixedSize.height ? peak.y - h : peak.y) + fy;
  Score s;
  s.angleRad = angleRad;
  const double total = m_sumFixed2 + sumMoving2;
  s.cost = total > 0 ? std::max(0.0, (total - 2 * maxVal) / total) : 1.0;
  s.shift = {tx, ty};
  return s;
}

Transform RotationCorrelator::transform(const Score& s) const {
  return translate(s.shift.x, s.shift.y) * canvasTransform(s.angleRad, m_moving.size(), m_canvas);
}

}  // namespace wsi
