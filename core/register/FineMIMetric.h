#pragma once
// Internal to FineMI: Mattes mutual information of two images over random samples, with its
// analytic gradient with respect to a centred, scaled 2-D affine (Mattes et al. 2003; elastix's
// AdvancedMattesMutualInformation with the fast, low-memory two-pass gradient).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace wsi::fine {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// The affine fixed->moving in full-resolution ROI px, parameterised about the ROI centre c with the
// matrix part scaled by the ROI's RMS radius r, so that a unit change of any parameter moves points
// by about one pixel (elastix-style parameter scaling):  T(x) = c + (I + M/r)(x - c) + t,
// p = (M00, M01, M10, M11, tx, ty).
struct AffineFrame {
  double cx = 0, cy = 0, r = 1;
  double width = 1, height = 1;  // ROI size, for the displacement bound
  Eigen::Matrix3d fixedToMoving(const Vec6& p) const;
  // Largest displacement of an ROI point caused by the parameter change dp (attained at a corner).
  double maxDisplacement(const Vec6& dp) const;
};

// Portable deterministic random numbers (std distributions differ between libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : m_state(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint64_t next();
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)); }

 private:
  std::uint64_t m_state;
};

struct Sample {
  float x, y;  // level px (continuous)
};

// One pyramid level. The fixed image, the moving image and the moving gradient are interleaved in
// one CV_32FC4 image (fixed, moving, d/dx, d/dy) so that a sample touches few cache lines.
struct MiLevel {
  double scale = 1;  // full-resolution px per level px
  cv::Mat packed;
  std::vector<std::uint32_t> candidates;  // (y << 16) | x of the fixed pixels inside the mask
  bool everywhere = true;                 // no mask: every pixel is a candidate
  float fixedMin = 0, fixedMax = 1, movingMin = 0, movingMax = 1;
  int cols() const { return packed.cols; }
  int rows() const { return packed.rows; }
  bool empty() const { return everywhere ? packed.empty() : candidates.empty(); }
};

MiLevel makeLevel(const cv::Mat& fixed, const cv::Mat& moving, const cv::Mat& mask, double scale);

struct MiValue {
  double mi = 0;
  int valid = 0;  // samples that mapped inside the moving image
  Vec6 gradient = Vec6::Zero();
};

class MattesMI {
 public:
  MattesMI(const MiLevel& level, int bins);
  // Random coordinates (elastix RandomCoordinate sampler) around random candidate pixels.
  void draw(int count, Rng& rng, std::vector<Sample>& out) const;
  // MI of the samples under p (and dMI/dp if withGradient).
  MiValue evaluate(const std::vector<Sample>& samples, const Vec6& p, const AffineFrame& frame, bool withGradient);

 private:
  struct Hit {
    int bin;       // moving histogram bin of the first of four cubic weights
    float frac;    // fractional part of the continuous moving bin coordinate
    float gx, gy;  // moving gradient per full-resolution px
    float u, v;    // (x - c) / r
    int fixedBin;
  };
  void sortedPixels(int count, Rng& rng, std::vector<std::uint32_t>& out) const;
  void accumulate(const std::vector<Sample>& samples, const Eigen::Matrix3d& t, const AffineFrame& frame);
  double finishHistogram();
  Vec6 gradient() const;

  const MiLevel& m_level;
  int m_bins;
  double m_fixedBinWidth, m_movingBinWidth;
  std::vector<Hit> m_hits;
  mutable std::vector<std::uint32_t> m_drawn, m_sorted, m_rowStart;
  std::vector<float> m_joint, m_logRatio;  // bins x bins, row = fixed bin
};

}  // namespace wsi::fine
