#include "bench/RealDataTools.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/io/SlideFactory.h"

namespace bench {
namespace {

// Level-0 position of pixel q of a grid read at downsample ds from level-0 origin o: o + ds q + (ds - 1)/2
// (the pixel-centre convention of SlideSource::readRegionAt and core/common/Transform.h).
cv::Matx33d gridToLevel0(const cv::Point& origin, double ds) {
  const double half = 0.5 * (ds - 1.0);
  return {ds, 0.0, origin.x + half, 0.0, ds, origin.y + half, 0.0, 0.0, 1.0};
}

struct WarpedTiles {
  cv::Mat rgb;      // moving seen in the fixed grid
  cv::Mat covered;  // 255 where the moving slide exists
};

cv::Rect mappedBounds(const cv::Matx33d& outToMoving0, const cv::Size& size, double margin) {
  std::vector<cv::Point2d> corners = {
      {0, 0}, {double(size.width), 0}, {0, double(size.height)}, {double(size.width), double(size.height)}};
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& c : corners) {
    const cv::Vec3d p = outToMoving0 * cv::Vec3d(c.x, c.y, 1.0);
    x0 = std::min(x0, p[0]), y0 = std::min(y0, p[1]), x1 = std::max(x1, p[0]), y1 = std::max(y1, p[1]);
  }
  return {int(std::floor(x0 - margin)), int(std::floor(y0 - margin)), int(std::ceil(x1 - x0 + 2 * margin)),
          int(std::ceil(y1 - y0 + 2 * margin))};
}

// dst(q) = moving(M^-1 gridToLevel0(box, ds) q), the moving slide read at the same downsample.
WarpedTiles warpAt(const wsi::SlideSource& moving, const cv::Matx33d& m, const cv::Rect& box, double ds,
                   const cv::Size& outSize) {
  const cv::Matx33d outToMoving0 = m.inv() * gridToLevel0(box.tl(), ds);
  const cv::Rect src = mappedBounds(outToMoving0, outSize, 4 * ds + 4);
  const cv::Mat patch = moving.readRegionAt(ds, src);
  const cv::Matx33d a = gridToLevel0(src.tl(), ds).inv() * outToMoving0;  // out px -> patch px
  const cv::Matx23d a23(a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2));
  WarpedTiles w;
  cv::warpAffine(patch, w.rgb, a23, outSize, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar(255, 255, 255));
  const cv::Size m0 = moving.levelSize(0);
  const cv::Point in0(int(std::ceil(-src.x / ds)), int(std::ceil(-src.y / ds)));
  const cv::Point in1(int(std::floor((m0.width - src.x) / ds)), int(std::floor((m0.height - src.y) / ds)));
  cv::Mat inside = cv::Mat::zeros(patch.size(), CV_8U);
  inside(cv::Rect(in0, in1) & cv::Rect(0, 0, patch.cols, patch.rows)).setTo(255);
  cv::warpAffine(inside, w.covered, a23, outSize, cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
  return w;
}

cv::Mat greyFloat(const cv::Mat& rgb) {
  cv::Mat grey, f;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(f, CV_32F);
  return f;
}

double stdDev(const cv::Mat& m) {
  cv::Scalar mean, sd;
  cv::meanStdDev(m, mean, sd);
  return sd[0];
}

std::string matrixJson(const cv::Mat& a23) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "[[%.10g, %.10g, %.10g], [%.10g, %.10g, %.10g], [0, 0, 1]]", a23.at<double>(0, 0),
                a23.at<double>(0, 1), a23.at<double>(0, 2), a23.at<double>(1, 0), a23.at<double>(1, 1),
                a23.at<double>(1, 2));
  return buf;
}

// Sub-pixel shift of tile r of b against tile r of a, from the phase-correlation estimate d: ECC
// (OpenCV findTransformECC, translation only — correlation-based, so insensitive to gain and offset
// between scanners) of a's tile inside b's tile grown by a margin. OpenCV's phaseCorrelate alone is
// biased towards whole pixels (0.5 px measured as 0.15 px). Returns false when ECC does not converge.
bool refineShift(const cv::Mat& a, const cv::Mat& b, const cv::Rect& r, cv::Point2d& d, double& ecc) {
  const int margin = r.width / 4;
  const cv::Rect grown =
      (r - cv::Point(margin, margin) + cv::Size(2 * margin, 2 * margin)) & cv::Rect(0, 0, b.cols, b.rows);
  const cv::Point off = r.tl() - grown.tl();
  cv::Mat warp = (cv::Mat_<float>(2, 3) << 1, 0, float(d.x + off.x), 0, 1, float(d.y + off.y));
  try {
    ecc = cv::findTransformECC(a(r), b(grown), warp, cv::MOTION_TRANSLATION,
                               cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-4),
                               cv::noArray(), 3);
  } catch (const cv::Exception&) {
    return false;
  }
  d = {warp.at<float>(0, 2) - off.x, warp.at<float>(1, 2) - off.y};
  return true;
}

// One tile as a JSON object: centre c (level-0), the refined shift (dx, dy; phase correlation's when ECC
// does not converge, ecc is then -1), phase correlation's own shift and response, texture, coverage.
void printTile(const char* sep, const cv::Vec3d& c, const cv::Mat& a, const cv::Mat& b, const cv::Mat& covered,
               const cv::Rect& r, const cv::Mat& window) {
  const double sa = stdDev(a(r)), sb = stdDev(b(r)), cover = cv::mean(covered(r))[0] / 255.0;
  double response = 0.0, ecc = -1.0;
  cv::Point2d coarse(0, 0), shift(0, 0);
  if (sa > 0.5 && sb > 0.5) {
    // phaseCorrelate applies the window in place on a sub-matrix (OpenCV 4.6): give it copies.
    coarse = shift = cv::phaseCorrelate(a(r).clone(), b(r).clone(), window, &response);
    if (!refineShift(a, b, r, shift, ecc)) shift = coarse;
  }
  std::printf(
      "%s\n {\"x\": %.2f, \"y\": %.2f, \"dx\": %.4f, \"dy\": %.4f, \"ecc\": %.4f, \"pc_dx\": %.4f, "
      "\"pc_dy\": %.4f, \"response\": %.4f, \"std_fixed\": %.2f, \"std_moving\": %.2f, \"covered\": %.3f}",
      sep, c[0], c[1], shift.x, shift.y, ecc, coarse.x, coarse.y, response, sa, sb, cover);
}

// SIFT matches (ratio test) between the two slides' thumbnails, in level-0 px (moving -> fixed).
// Returns the fixed thumbnail's downsample.
double siftMatches(const std::string& fixed, const std::string& moving, int maxSide, std::vector<cv::Point2f>& src,
                   std::vector<cv::Point2f>& dst) {
  double ds[2] = {1.0, 1.0};
  std::vector<cv::KeyPoint> kp[2];
  cv::Mat desc[2];
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create(8000);
  const std::string paths[2] = {fixed, moving};
  for (int k = 0; k < 2; ++k) {
    cv::Mat grey;
    cv::cvtColor(wsi::openSlide(paths[k])->thumbnail(maxSide, &ds[k]), grey, cv::COLOR_RGB2GRAY);
    sift->detectAndCompute(grey, cv::noArray(), kp[k], desc[k]);
  }
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_L2).knnMatch(desc[1], desc[0], knn, 2);
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance > 0.75f * m[1].distance) continue;
    const cv::Point2f q = kp[1][size_t(m[0].queryIdx)].pt, p = kp[0][size_t(m[0].trainIdx)].pt;
    src.emplace_back(float(ds[1] * q.x + 0.5 * (ds[1] - 1)), float(ds[1] * q.y + 0.5 * (ds[1] - 1)));
    dst.emplace_back(float(ds[0] * p.x + 0.5 * (ds[0] - 1)), float(ds[0] * p.y + 0.5 * (ds[0] - 1)));
  }
  if (src.size() < 3) throw std::runtime_error("similarity: fewer than 3 SIFT matches");
  return ds[0];
}

// Least-squares rotation + translation src -> dst (2D Procrustes, closed form), as a 2x3 matrix.
cv::Mat rigidFit(const std::vector<cv::Point2f>& src, const std::vector<cv::Point2f>& dst) {
  cv::Point2d cs(0, 0), cd(0, 0);
  for (size_t k = 0; k < src.size(); ++k) cs += cv::Point2d(src[k]), cd += cv::Point2d(dst[k]);
  cs *= 1.0 / double(src.size()), cd *= 1.0 / double(src.size());
  double dot = 0, cross = 0;
  for (size_t k = 0; k < src.size(); ++k) {
    const cv::Point2d p = cv::Point2d(src[k]) - cs, q = cv::Point2d(dst[k]) - cd;
    dot += p.x * q.x + p.y * q.y, cross += p.x * q.y - p.y * q.x;
  }
  const double t = std::atan2(cross, dot), c = std::cos(t), s = std::sin(t);
  return (cv::Mat_<double>(2, 3) << c, -s, cd.x - (c * cs.x - s * cs.y), s, c, cd.y - (s * cs.x + c * cs.y));
}

}  // namespace

int tileResidual(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box, double ds,
                 int tile) {
  if (!(ds > 0) || tile < 8) throw std::runtime_error("tile-residual: DS must be > 0 and TILE >= 8");
  const wsi::SlidePtr f = wsi::openSlide(fixed), mv = wsi::openSlide(moving);
  const cv::Rect box0 = box & cv::Rect(cv::Point(0, 0), f->levelSize(0));
  if (box0.empty()) throw std::runtime_error("tile-residual: the box lies outside the fixed slide");
  // Read with a margin of a quarter tile, the room refineShift searches in, so that border tiles see the
  // same context as inner ones.
  const int margin = tile / 4, m0 = int(std::ceil(margin * ds));
  const cv::Rect read0(box0.x - m0, box0.y - m0, box0.width + 2 * m0, box0.height + 2 * m0);
  const cv::Mat fixedRgb = f->readRegionAt(ds, read0);
  const WarpedTiles w = warpAt(*mv, cv::Matx33d(m), read0, ds, fixedRgb.size());
  const cv::Mat a = greyFloat(fixedRgb), b = greyFloat(w.rgb);
  const cv::Point inner(int(std::lround(m0 / ds)), int(std::lround(m0 / ds)));
  const cv::Size innerSize(int(std::lround(box0.width / ds)), int(std::lround(box0.height / ds)));
  cv::Mat window;
  cv::createHanningWindow(window, cv::Size(tile, tile), CV_32F);
  std::printf("{\"downsample\": %.6g, \"tile\": %d, \"box\": [%d, %d, %d, %d], \"tiles\": [", ds, tile, box0.x, box0.y,
              box0.width, box0.height);
  const char* sep = "";
  for (int y = inner.y; y + tile <= inner.y + innerSize.height; y += tile) {
    for (int x = inner.x; x + tile <= inner.x + innerSize.width; x += tile) {
      const cv::Vec3d c = gridToLevel0(read0.tl(), ds) * cv::Vec3d(x + 0.5 * (tile - 1), y + 0.5 * (tile - 1), 1.0);
      printTile(sep, c, a, b, w.covered, cv::Rect(x, y, tile, tile), window);
      sep = ",";
    }
  }
  std::printf("\n]}\n");
  return 0;
}

int checkerboard(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box, double ds,
                 const std::string& out) {
  const wsi::SlidePtr f = wsi::openSlide(fixed);
  cv::Mat board = f->readRegionAt(ds, box);
  const WarpedTiles w = warpAt(*wsi::openSlide(moving), cv::Matx33d(m), box, ds, board.size());
  const int cell = std::max(16, std::min(board.cols, board.rows) / 8);
  for (int y = 0; y < board.rows; ++y)
    for (int x = 0; x < board.cols; ++x)
      if (((x / cell) + (y / cell)) % 2) board.at<cv::Vec3b>(y, x) = w.rgb.at<cv::Vec3b>(y, x);
  cv::Mat bgr;
  cv::cvtColor(board, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(out, bgr)) throw std::runtime_error("cannot write " + out);
  return 0;
}

int exportPng(const std::string& slide, double dsx, double dsy, const std::string& out) {
  if (!(dsx >= 1.0) || !(dsy >= 1.0)) throw std::runtime_error("export-png: DSX and DSY must be >= 1");
  const wsi::SlidePtr s = wsi::openSlide(slide);
  const cv::Size size0 = s->levelSize(0);
  cv::Mat img = s->readRegionAt(std::min(dsx, dsy), cv::Rect(cv::Point(0, 0), size0));
  const cv::Size target(int(std::lround(size0.width / dsx)), int(std::lround(size0.height / dsy)));
  if (img.size() != target) cv::resize(img, img, target, 0, 0, cv::INTER_AREA);  // pixel centres stay aligned
  cv::Mat bgr;
  cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(out, bgr)) throw std::runtime_error("cannot write " + out);
  std::printf("%d %d\n", img.cols, img.rows);
  return 0;
}

int fitSimilarity(const std::string& fixed, const std::string& moving, int maxSide) {
  std::vector<cv::Point2f> src, dst;
  const double ds = siftMatches(fixed, moving, maxSide, src, dst);
  std::vector<uchar> inl;
  const cv::Mat a = cv::estimateAffinePartial2D(src, dst, inl, cv::RANSAC, 2.0 * ds, 5000, 0.999);
  if (a.empty()) throw std::runtime_error("similarity: RANSAC found no model");
  // The full affine on the same matches says whether one isotropic scale describes the pair; the rigid
  // least-squares fit to the similarity's inliers is what a rigid method could reach.
  const cv::Mat f = cv::estimateAffine2D(src, dst, cv::noArray(), cv::RANSAC, 2.0 * ds, 5000, 0.999);
  std::vector<cv::Point2f> si, di;
  for (size_t k = 0; k < src.size(); ++k)
    if (inl[k]) si.push_back(src[k]), di.push_back(dst[k]);
  const double sc = std::hypot(a.at<double>(0, 0), a.at<double>(1, 0));
  std::printf(
      "{\"scale\": %.6f, \"angle_deg\": %.4f, \"matches\": %zu, \"inliers\": %zu, \"matrix\": %s, "
      "\"affine\": %s, \"rigid\": %s}\n",
      sc, std::atan2(a.at<double>(1, 0), a.at<double>(0, 0)) * 180.0 / CV_PI, src.size(), si.size(),
      matrixJson(a).c_str(), f.empty() ? "null" : matrixJson(f).c_str(), matrixJson(rigidFit(si, di)).c_str());
  return 0;
}

}  // namespace bench
