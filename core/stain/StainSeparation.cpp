#include "core/stain/StainSeparation.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

namespace {

cv::Vec3d unit(const cv::Vec3d& v) {
  const double n = cv::norm(v);
  return n > 0 ? v / n : v;
}

double angleDeg(const cv::Vec3d& a, const cv::Vec3d& b) {
  return std::acos(std::clamp(unit(a).dot(unit(b)), -1.0, 1.0)) * 180.0 / CV_PI;
}

const std::array<float, 256>& odTable() {
  static const std::array<float, 256> t = [] {
    std::array<float, 256> v{};
    for (int i = 0; i < 256; ++i) v[size_t(i)] = float(-std::log10((i + 1.0) / 256.0));
    return v;
  }();
  return t;
}

// Stained pixels' OD (rows of 3), at most ~100k of them, evenly strided.
std::vector<Eigen::Vector3d> stainedSamples(const cv::Mat& od, const cv::Mat& mask, double minOd) {
  const size_t total = od.total();
  const size_t stride = std::max<size_t>(1, total / 100000);
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < total; i += stride) {
    const int y = int(i / size_t(od.cols)), x = int(i % size_t(od.cols));
    if (!mask.empty() && !mask.at<uchar>(y, x)) continue;
    const cv::Vec3f v = od.at<cv::Vec3f>(y, x);
    if (v[0] > minOd && v[1] > minOd && v[2] > minOd) out.emplace_back(v[0], v[1], v[2]);
  }
  return out;
}

double percentileOf(std::vector<double> v, double p) {
  const size_t k = std::min(v.size() - 1, size_t(std::lround(p / 100.0 * double(v.size() - 1))));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

// Macenko: the two extreme directions of the stained OD in its principal plane; false if too few pixels.
bool macenko(const std::vector<Eigen::Vector3d>& s, double percentile, cv::Vec3d& a, cv::Vec3d& b) {
  if (s.size() < 200) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : s) mean += v;
  mean /= double(s.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : s) cov += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
  if (e1(0) < 0) e1 = -e1;
  if (e2(0) < 0) e2 = -e2;
  std::vector<double> phi(s.size());
  for (size_t i = 0; i < s.size(); ++i) phi[i] = std::atan2(s[i].dot(e2), s[i].dot(e1));
  const double lo = percentileOf(phi, percentile), hi = percentileOf(phi, 100.0 - percentile);
  const Eigen::Vector3d va = std::cos(lo) * e1 + std::sin(lo) * e2, vb = std::cos(hi) * e1 + std::sin(hi) * e2;
  a = unit(cv::Vec3d(va(0), va(1), va(2)) * (va.sum() < 0 ? -1.0 : 1.0));
  b = unit(cv::Vec3d(vb(0), vb(1), vb(2)) * (vb.sum() < 0 ? -1.0 : 1.0));
  return true;
}

}  // namespace

std::vector<std::string> StainParams::validate() const {
  std::vector<std::string> p;
  check::range(p, "minOpticalDensity", minOpticalDensity, 0.0, 2.0);
  check::range(p, "percentile", percentile, 0.0, 25.0);
  check::range(p, "maxAngleDeg", maxAngleDeg, 0.0, 90.0);
  check::range(p, "minSeparationDeg", minSeparationDeg, 0.0, 90.0);
  return p;
}

cv::Vec3d StainVectors::reference(double r, double g, double b) { return unit(cv::Vec3d(r, g, b)); }

Json stainBasisToJson(const StainBasis& b) {
  const cv::Vec3d& h = b.vectors.hematoxylin;
  return {{"hematoxylin", {h[0], h[1], h[2]}}, {"estimated", b.estimated}, {"angle_deg", b.angleDeg}, {"note", b.note}};
}

cv::Mat opticalDensity(const cv::Mat& rgb) {
  CV_Assert(rgb.type() == CV_8UC3);
  const auto& t = odTable();
  cv::Mat od(rgb.size(), CV_32FC3);
  for (int y = 0; y < rgb.rows; ++y) {
    const uchar* in = rgb.ptr<uchar>(y);
    float* out = od.ptr<float>(y);
    for (int x = 0; x < 3 * rgb.cols; ++x) out[x] = t[in[x]];
  }
  return od;
}

StainBasis estimateStainBasis(const cv::Mat& rgb, const cv::Mat& mask, const StainParams& params) {
  StainBasis basis;
  if (!params.estimateHematoxylin || rgb.type() != CV_8UC3) return basis;
  cv::Vec3d a, b;
  if (!macenko(stainedSamples(opticalDensity(rgb), mask, params.minOpticalDensity), params.percentile, a, b)) {
    basis.note = "too few stained pixels to estimate; reference vectors";
    return basis;
  }
  // Hematoxylin absorbs red most of all common stains (eosin, DAB and red chromogens far less).
  const cv::Vec3d h = a[0] >= b[0] ? a : b, other = a[0] >= b[0] ? b : a;
  const double toReference = angleDeg(h, basis.vectors.hematoxylin), separation = angleDeg(h, other);
  basis.angleDeg = toReference;
  if (toReference > params.maxAngleDeg || separation < params.minSeparationDeg) {
    basis.note = "estimate " + check::num(std::round(toReference)) + " deg from the reference, " +
                 check::num(std::round(separation)) + " deg from the other stain; reference vectors";
    return basis;
  }
  basis.vectors.hematoxylin = h;
  basis.estimated = true;
  return basis;
}

cv::Mat hematoxylinAmount(const cv::Mat& rgb, const StainBasis& basis) {
  const StainVectors& v = basis.vectors;
  cv::Matx33d s;
  for (int c = 0; c < 3; ++c) s(c, 0) = v.hematoxylin[c], s(c, 1) = v.eosin[c], s(c, 2) = v.dab[c];
  const cv::Matx33d inv = s.inv();
  const float w0 = float(inv(0, 0)), w1 = float(inv(0, 1)), w2 = float(inv(0, 2));
  const cv::Mat od = opticalDensity(rgb);
  cv::Mat out(rgb.size(), CV_32F);
  for (int y = 0; y < od.rows; ++y) {
    const float* p = od.ptr<float>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < od.cols; ++x, p += 3) o[x] = std::max(0.f, w0 * p[0] + w1 * p[1] + w2 * p[2]);
  }
  return out;
}

cv::Mat meanOpticalDensity(const cv::Mat& rgb) {
  CV_Assert(rgb.type() == CV_8UC3);
  const auto& t = odTable();
  cv::Mat out(rgb.size(), CV_32F);
  for (int y = 0; y < rgb.rows; ++y) {
    const uchar* in = rgb.ptr<uchar>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x, in += 3) o[x] = (t[in[0]] + t[in[1]] + t[in[2]]) / 3.f;
  }
  return out;
}

cv::Mat amountToGrey(const cv::Mat& amount) {
  static const std::array<uchar, 1024> lut = [] {
    std::array<uchar, 1024> t{};
    for (int i = 0; i < 1024; ++i) t[size_t(i)] = uchar(std::lround(255.0 * std::pow(10.0, -(i + 0.5) / 256.0)));
    return t;
  }();
  cv::Mat out(amount.size(), CV_8U);
  for (int y = 0; y < amount.rows; ++y) {
    const float* a = amount.ptr<float>(y);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < amount.cols; ++x) o[x] = lut[size_t(std::clamp(int(a[x] * 256.f), 0, 1023))];
  }
  return out;
}

cv::Mat stainImage(const cv::Mat& rgb, StainChannel channel, const StainBasis& basis) {
  if (rgb.type() == CV_8UC1) return rgb;
  if (rgb.type() != CV_8UC3) throw UsageError("stain", "expected an 8-bit RGB or grey image");
  switch (channel) {
    case StainChannel::Hematoxylin: return amountToGrey(hematoxylinAmount(rgb, basis));
    case StainChannel::OpticalDensity: return amountToGrey(meanOpticalDensity(rgb));
    case StainChannel::Luminance: break;
  }
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

}  // namespace wsi
