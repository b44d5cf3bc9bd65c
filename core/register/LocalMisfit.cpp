#include "core/register/LocalMisfit.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

constexpr int kMaxBlockSide = 192;           // blocks are matched at most this many px a side
constexpr int kSearchPx = 16;                // ± this many px (at that size) are searched
constexpr int kEdgeReachPx = 12;             // 3 × the band-pass's wide σ
constexpr double kMinTissueFraction = 0.25;  // a block may be mostly lumen: its wall is what aligns

// Sub-pixel offset of a peak from its two neighbours (a parabola through the three).
double parabolaOffset(float left, float centre, float right) {
  const double d = double(left) - 2.0 * centre + right;
  return std::abs(d) > 1e-9 ? std::clamp(0.5 * (left - right) / d, -0.5, 0.5) : 0.0;
}

}  // namespace

// Each block's residual shift is found by normalised cross-correlation (cv::matchTemplate) of the
// fixed block's inner part within the moving block, over a bounded search window: an unrelated
// peak far away (which phase correlation over the whole block can pick) cannot win, and the
// correlation value is a reliability that means the same for every stain.
LocalMisfit measureLocalMisfit(const RoiImage& fixed, const RoiImage& moving, const Transform& estimate, double ds,
                               double minResponse) {
  LocalMisfit out;
  out.levelDs = ds;
  if (fixed.grey.empty() || moving.grey.empty() || fixed.tissue.empty() || moving.tissue.empty()) return out;
  const cv::Size size = fixed.grey.size();
  const int side = std::min(size.width, size.height) / 2;
  if (side < 4 * kSearchPx) return out;
  cv::Mat warped, warpedTissue;
  cv::warpAffine(moving.grey, warped, toCvAffine(estimate), size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(255));
  cv::warpAffine(moving.tissue, warpedTissue, toCvAffine(estimate), size, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                 cv::Scalar(0));
  // Work on images whose blocks are at most kMaxBlockSide px: the shift is scaled back below.
  const double shrink = std::min(1.0, double(kMaxBlockSide) / side);
  cv::Mat f, m, ft = fixed.tissue, mt = warpedTissue;
  fixed.grey.convertTo(f, CV_32F);
  warped.convertTo(m, CV_32F);
  if (shrink < 1.0) {
    cv::resize(f, f, cv::Size(), shrink, shrink, cv::INTER_AREA);
    cv::resize(m, m, cv::Size(), shrink, shrink, cv::INTER_AREA);
    cv::resize(ft, ft, f.size(), 0, 0, cv::INTER_NEAREST);
    cv::resize(mt, mt, f.size(), 0, 0, cv::INTER_NEAREST);
  }
  // Band-pass (a difference of Gaussians), kept only well inside the tissue: the match follows the
  // fine texture — nuclei, fibres — that the two sections share, not the edges of a lumen or of the
  // tissue, which move from one section to the next with the vessel.
  // The wide Gaussian (σ 4) reaches about 3σ: an edge outside the kept region still answers up to
  // 12 px inside it, so the kept region is the tissue eroded by that much.
  const cv::Mat disk = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * kEdgeReachPx + 1, 2 * kEdgeReachPx + 1});
  cv::Mat inside, insideMoving;
  cv::erode(ft, inside, disk);
  cv::erode(mt, insideMoving, disk);
  for (auto [img, mask] : {std::pair{&f, &inside}, std::pair{&m, &insideMoving}}) {
    cv::Mat wide;
    cv::GaussianBlur(*img, wide, cv::Size(), 4.0);
    cv::GaussianBlur(*img, *img, cv::Size(), 1.0);
    *img -= wide;
    img->setTo(0, *mask == 0);
  }
  const int b = std::min({int(std::lround(side * shrink)), f.cols, f.rows});
  const double toLevel0 = ds / shrink;
  std::vector<double> shifts;
  for (int gy = 0; gy < 3; ++gy)
    for (int gx = 0; gx < 3; ++gx) {
      const int x0 = std::clamp(int(std::lround((gx + 1) * f.cols / 4.0 - b / 2.0)), 0, f.cols - b);
      const int y0 = std::clamp(int(std::lround((gy + 1) * f.rows / 4.0 - b / 2.0)), 0, f.rows - b);
      const cv::Rect block(x0, y0, b, b), inner(x0 + kSearchPx, y0 + kSearchPx, b - 2 * kSearchPx, b - 2 * kSearchPx);
      cv::Mat both;
      cv::bitwise_and(ft(block), mt(block), both);
      if (cv::countNonZero(both) < kMinTissueFraction * b * b) continue;
      cv::Mat score;
      cv::matchTemplate(m(block), f(inner), score, cv::TM_CCOEFF_NORMED);
      double peak = 0;
      cv::Point at;
      cv::minMaxLoc(score, nullptr, &peak, nullptr, &at);
      if (!(peak > minResponse)) continue;
      // A best match on the edge of the search window is no peak: the correlation still rises
      // outward, toward something the window does not reach (a neighbouring wall or lumen), or the
      // block has none. Such a block is not counted (it read a steady ~20 px on aligned pairs).
      if (at.x == 0 || at.y == 0 || at.x + 1 == score.cols || at.y + 1 == score.rows) continue;
      double dx = at.x - kSearchPx, dy = at.y - kSearchPx;
      dx +=
          parabolaOffset(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x), score.at<float>(at.y, at.x + 1));
      dy +=
          parabolaOffset(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x), score.at<float>(at.y + 1, at.x));
      const double px = std::hypot(dx, dy) * toLevel0;
      shifts.push_back(px);
      if (gx == 1 && gy == 1) out.centrePx = px;
    }
  std::sort(shifts.begin(), shifts.end(), std::greater<>());
  out.blocks = int(shifts.size());
  if (!shifts.empty()) out.maxPx = shifts[0];
  if (shifts.size() >= 2) out.secondPx = shifts[1];
  if (!shifts.empty()) {
    const size_t n = shifts.size();
    out.medianPx = n % 2 ? shifts[n / 2] : 0.5 * (shifts[n / 2 - 1] + shifts[n / 2]);
  }
  return out;
}

}  // namespace wsi
