#include "core/register/FineMIMetric.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi::fine {

namespace {

// Cubic B-spline weights beta3(k - xi) of the four bins k = floor(xi) - 1 .. floor(xi) + 2, with
// t = xi - floor(xi), and their derivatives beta3'(k - xi).
inline void cubicWeights(float t, float w[4]) {
  const float s = 1.f - t, t2 = t * t, s2 = s * s;
  w[0] = s2 * s * (1.f / 6.f);
  w[1] = 2.f / 3.f - t2 + 0.5f * t2 * t;
  w[2] = 2.f / 3.f - s2 + 0.5f * s2 * s;
  w[3] = t2 * t * (1.f / 6.f);
}

inline void cubicDerivatives(float t, float d[4]) {
  const float s = 1.f - t;
  d[0] = 0.5f * s * s;
  d[1] = 2.f * t - 1.5f * t * t;
  d[2] = -2.f * s + 1.5f * s * s;
  d[3] = -0.5f * t * t;
}

struct Texel {
  float fixed, moving, gx, gy;
};

// Bilinear weights of the four texels around (x0 + fx, y0 + fy).
struct Bilinear {
  const Texel *t00, *t01, *t10, *t11;
  float w00, w01, w10, w11;
  Bilinear(const cv::Mat& packed, int x0, int y0, float fx, float fy) {
    t00 = packed.ptr<Texel>(y0) + x0;
    t01 = t00 + 1;
    t10 = packed.ptr<Texel>(y0 + 1) + x0;
    t11 = t10 + 1;
    w00 = (1 - fx) * (1 - fy);
    w01 = fx * (1 - fy);
    w10 = (1 - fx) * fy;
    w11 = fx * fy;
  }
  float operator()(float Texel::*c) const { return w00 * t00->*c + w01 * t01->*c + w10 * t10->*c + w11 * t11->*c; }
};

// Fixed value at a continuous position clamped into the image.
float fixedAt(const cv::Mat& packed, float x, float y) {
  x = std::clamp(x, 0.f, static_cast<float>(packed.cols - 1));
  y = std::clamp(y, 0.f, static_cast<float>(packed.rows - 1));
  const int x0 = std::max(0, std::min(static_cast<int>(x), packed.cols - 2));
  const int y0 = std::max(0, std::min(static_cast<int>(y), packed.rows - 2));
  return Bilinear(packed, x0, y0, x - static_cast<float>(x0), y - static_cast<float>(y0))(&Texel::fixed);
}

void rangeOf(const cv::Mat& m, float& lo, float& hi) {
  double a = 0, b = 0;
  cv::minMaxLoc(m, &a, &b);
  lo = static_cast<float>(a);
  hi = static_cast<float>(b);
}

}  // namespace

Eigen::Matrix3d AffineFrame::fixedToMoving(const Vec6& p) const {
  Eigen::Matrix2d a;
  a << 1 + p[0] / r, p[1] / r, p[2] / r, 1 + p[3] / r;
  const Eigen::Vector2d c(cx, cy);
  const Eigen::Vector2d t = c + Eigen::Vector2d(p[4], p[5]) - a * c;
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = a;
  m.topRightCorner<2, 1>() = t;
  return m;
}

double AffineFrame::maxDisplacement(const Vec6& dp) const {
  double best = 0;
  for (const double x : {0.0, width - 1})
    for (const double y : {0.0, height - 1}) {
      const double u = (x - cx) / r, v = (y - cy) / r;
      const double dx = dp[0] * u + dp[1] * v + dp[4], dy = dp[2] * u + dp[3] * v + dp[5];
      best = std::max(best, std::hypot(dx, dy));
    }
  return best;
}

std::uint64_t Rng::next() {  // splitmix64
  std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

MiLevel makeLevel(const cv::Mat& fixed, const cv::Mat& moving, const cv::Mat& mask, double scale) {
  MiLevel level;
  level.scale = scale;
  cv::Mat gx, gy;
  cv::Sobel(moving, gx, CV_32F, 1, 0, 1, 0.5 / scale);  // central differences, per full-resolution px
  cv::Sobel(moving, gy, CV_32F, 0, 1, 1, 0.5 / scale);
  cv::merge(std::vector<cv::Mat>{fixed, moving, gx, gy}, level.packed);
  rangeOf(fixed, level.fixedMin, level.fixedMax);
  rangeOf(moving, level.movingMin, level.movingMax);
  level.everywhere = mask.empty() || cv::countNonZero(mask) == mask.rows * mask.cols;
  if (level.everywhere) return level;
  for (int y = 0; y < fixed.rows; ++y) {
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < fixed.cols; ++x)
      if (m[x]) level.candidates.push_back(static_cast<std::uint32_t>(y) << 16 | static_cast<std::uint32_t>(x));
  }
  return level;
}

MattesMI::MattesMI(const MiLevel& level, int bins)
    : m_level(level), m_bins(bins), m_joint(static_cast<std::size_t>(bins * bins)),
      m_logRatio(static_cast<std::size_t>(bins * bins)) {
  m_fixedBinWidth = std::max(1e-12, static_cast<double>(level.fixedMax - level.fixedMin) / (bins - 1));
  m_movingBinWidth = std::max(1e-12, static_cast<double>(level.movingMax - level.movingMin) / (bins - 5));
}

// Random pixels as (y << 16) | x, counting-sorted by row so that the image is swept in memory order.
void MattesMI::sortedPixels(int count, Rng& rng, std::vector<std::uint32_t>& out) const {
  const std::size_t rows = static_cast<std::size_t>(m_level.rows()), cols = static_cast<std::size_t>(m_level.cols());
  m_drawn.resize(static_cast<std::size_t>(count));
  m_rowStart.assign(rows + 1, 0);
  for (auto& d : m_drawn) {
    if (m_level.everywhere) {
      const auto y = static_cast<std::uint32_t>(rng.below(rows));
      d = y << 16 | static_cast<std::uint32_t>(rng.below(cols));
    } else {
      d = m_level.candidates[rng.below(m_level.candidates.size())];
    }
    ++m_rowStart[(d >> 16) + 1];
  }
  for (std::size_t r = 1; r < m_rowStart.size(); ++r) m_rowStart[r] += m_rowStart[r - 1];
  out.resize(m_drawn.size());
  for (const std::uint32_t d : m_drawn) out[m_rowStart[d >> 16]++] = d;
}

void MattesMI::draw(int count, Rng& rng, std::vector<Sample>& out) const {
  sortedPixels(count, rng, m_sorted);
  out.resize(m_sorted.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {static_cast<float>(m_sorted[i] & 0xFFFFu) + static_cast<float>(rng.uniform()) - 0.5f,
              static_cast<float>(m_sorted[i] >> 16) + static_cast<float>(rng.uniform()) - 0.5f};
}

// The fixed value (box window: one bin) and the moving value (cubic window: four bins) of each
// sample, looked up together so that both touch the same cache lines while T is near identity.
void MattesMI::accumulate(const std::vector<Sample>& samples, const Eigen::Matrix3d& t, const AffineFrame& frame) {
  std::fill(m_joint.begin(), m_joint.end(), 0.f);
  m_hits.clear();
  const cv::Mat& img = m_level.packed;
  // T in level px: x_level -> T(x_level * s) / s.
  const float s = static_cast<float>(m_level.scale);
  const float a00 = static_cast<float>(t(0, 0)), a01 = static_cast<float>(t(0, 1));
  const float a10 = static_cast<float>(t(1, 0)), a11 = static_cast<float>(t(1, 1));
  const float tx = static_cast<float>(t(0, 2)) / s, ty = static_cast<float>(t(1, 2)) / s;
  const float maxX = static_cast<float>(img.cols - 1), maxY = static_cast<float>(img.rows - 1);
  const float mLo = m_level.movingMin, mInv = static_cast<float>(1.0 / m_movingBinWidth);
  const float fLo = m_level.fixedMin, fInv = static_cast<float>(1.0 / m_fixedBinWidth);
  const float xiMax = static_cast<float>(m_bins - 3), fMaxBin = static_cast<float>(m_bins - 1);
  const float cx = static_cast<float>(frame.cx), cy = static_cast<float>(frame.cy);
  const float invR = static_cast<float>(1.0 / frame.r);
  for (const Sample& smp : samples) {
    const float mx = a00 * smp.x + a01 * smp.y + tx, my = a10 * smp.x + a11 * smp.y + ty;
    if (!(mx >= 0.f && my >= 0.f && mx < maxX && my < maxY)) continue;  // also rejects NaN
    const int x0 = static_cast<int>(mx), y0 = static_cast<int>(my);
    const Bilinear b(img, x0, y0, mx - static_cast<float>(x0), my - static_cast<float>(y0));
    const float xi = std::clamp(2.f + (b(&Texel::moving) - mLo) * mInv, 2.f, xiMax);
    const int fixedBin = static_cast<int>(std::clamp((fixedAt(img, smp.x, smp.y) - fLo) * fInv, 0.f, fMaxBin) + 0.5f);
    const int whole = static_cast<int>(xi), first = whole - 1;  // cubic support: first .. first + 3
    const float frac = xi - static_cast<float>(whole);
    float w[4];
    cubicWeights(frac, w);
    float* row = &m_joint[static_cast<std::size_t>(fixedBin * m_bins + first)];
    for (int k = 0; k < 4; ++k) row[k] += w[k];
    const float fx = smp.x * s, fy = smp.y * s;  // full-resolution px
    m_hits.push_back({first, frac, b(&Texel::gx), b(&Texel::gy), (fx - cx) * invR, (fy - cy) * invR, fixedBin});
  }
}

// Normalises the joint histogram, fills log(p / p_moving) for the gradient, returns MI.
double MattesMI::finishHistogram() {
  const double n = static_cast<double>(m_hits.size());
  std::vector<double> pf(static_cast<std::size_t>(m_bins), 0.0), pm(static_cast<std::size_t>(m_bins), 0.0);
  for (int i = 0; i < m_bins; ++i)
    for (int k = 0; k < m_bins; ++k) {
      float& p = m_joint[static_cast<std::size_t>(i * m_bins + k)];
      p = static_cast<float>(p / n);
      pf[static_cast<std::size_t>(i)] += p;
      pm[static_cast<std::size_t>(k)] += p;
    }
  double mi = 0;
  for (int i = 0; i < m_bins; ++i)
    for (int k = 0; k < m_bins; ++k) {
      const std::size_t at = static_cast<std::size_t>(i * m_bins + k);
      const double p = m_joint[at];
      if (p > 1e-16) {
        const double ratio = p / pm[static_cast<std::size_t>(k)];
        m_logRatio[at] = static_cast<float>(std::log(ratio));
        mi += p * std::log(ratio / pf[static_cast<std::size_t>(i)]);
      } else {
        m_logRatio[at] = 0;
      }
    }
  return mi;
}

// dMI/dp = sum_{i,k} dp(i,k)/dp * log(p(i,k) / p_m(k)) (the fixed marginal does not depend on p),
// with dp(i,k)/dp = -1/N * sum_x beta3'(k - xi(x)) * dxi/dp and dxi/dp = grad M . dT/dp / binWidth.
Vec6 MattesMI::gradient() const {
  double g[6] = {0, 0, 0, 0, 0, 0};
  for (const Hit& h : m_hits) {
    const float* row = &m_logRatio[static_cast<std::size_t>(h.fixedBin * m_bins + h.bin)];
    float d[4];
    cubicDerivatives(h.frac, d);
    const float w = d[0] * row[0] + d[1] * row[1] + d[2] * row[2] + d[3] * row[3];
    const double wx = w * h.gx, wy = w * h.gy;
    g[0] += wx * h.u;
    g[1] += wx * h.v;
    g[2] += wy * h.u;
    g[3] += wy * h.v;
    g[4] += wx;
    g[5] += wy;
  }
  const double scale = -1.0 / (static_cast<double>(m_hits.size()) * m_movingBinWidth);
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = g[i] * scale;
  return out;
}

MiValue MattesMI::evaluate(const std::vector<Sample>& samples, const Vec6& p, const AffineFrame& frame,
                           bool withGradient) {
  accumulate(samples, frame.fixedToMoving(p), frame);
  MiValue out;
  out.valid = static_cast<int>(m_hits.size());
  if (m_hits.empty()) return out;
  out.mi = finishHistogram();
  if (withGradient) out.gradient = gradient();
  return out;
}

}  // namespace wsi::fine
