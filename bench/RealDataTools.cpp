#include "bench/RealDataTools.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/common/Transform.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"

namespace bench {
namespace {

wsi::Transform toTransform(const cv::Mat& m) {
  wsi::Transform t;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t(r, c) = m.at<double>(r, c);
  return t;
}

// Level-0 px of the fixed box's grid point (x, y) read at `ds` from `origin` (Transform.h pixelScale).
wsi::Transform gridToLevel0(const cv::Point& origin, double ds) {
  return wsi::rigid(0, origin.x, origin.y) * wsi::pixelScale(ds);
}

// Does the tile (grid px) map, all four corners, inside the moving slide? (Affine maps keep it convex.)
bool tileCovered(const wsi::Transform& gridToMoving0, const cv::Rect& r, const cv::Size& moving0) {
  for (const cv::Point2d c : {cv::Point2d(r.x - 0.5, r.y - 0.5), cv::Point2d(r.br().x - 0.5, r.y - 0.5),
                              cv::Point2d(r.x - 0.5, r.br().y - 0.5), cv::Point2d(r.br().x - 0.5, r.br().y - 0.5)}) {
    const cv::Point2d p = wsi::apply(gridToMoving0, c);
    if (p.x < -0.5 || p.y < -0.5 || p.x > moving0.width - 0.5 || p.y > moving0.height - 0.5) return false;
  }
  return true;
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
void printTile(const char* sep, const cv::Point2d& c, const cv::Mat& a, const cv::Mat& b, bool covered,
               const cv::Rect& r, const cv::Mat& window) {
  const double sa = stdDev(a(r)), sb = stdDev(b(r)), cover = covered ? 1.0 : 0.0;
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
      sep, c.x, c.y, shift.x, shift.y, ecc, coarse.x, coarse.y, response, sa, sb, cover);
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
  // Both through the product's own warp (core/register/WarpedRegion.h), the fixed one by the identity.
  const cv::Mat a = wsi::luminance(wsi::renderWarped(*f, wsi::identity(), ds, read0));
  const cv::Mat b = wsi::luminance(wsi::renderWarped(*mv, toTransform(m), ds, read0));
  const wsi::Transform gridTo0 = gridToLevel0(read0.tl(), ds), gridToMoving0 = toTransform(m).inverse() * gridTo0;
  const cv::Point inner(int(std::lround(m0 / ds)), int(std::lround(m0 / ds)));
  const cv::Size innerSize(int(std::lround(box0.width / ds)), int(std::lround(box0.height / ds)));
  cv::Mat window;
  cv::createHanningWindow(window, cv::Size(tile, tile), CV_32F);
  std::printf("{\"downsample\": %.6g, \"tile\": %d, \"box\": [%d, %d, %d, %d], \"tiles\": [", ds, tile, box0.x, box0.y,
              box0.width, box0.height);
  const char* sep = "";
  for (int y = inner.y; y + tile <= inner.y + innerSize.height; y += tile) {
    for (int x = inner.x; x + tile <= inner.x + innerSize.width; x += tile) {
      const cv::Rect r(x, y, tile, tile);
      const cv::Point2d c = wsi::apply(gridTo0, cv::Point2d(x + 0.5 * (tile - 1), y + 0.5 * (tile - 1)));
      printTile(sep, c, a, b, tileCovered(gridToMoving0, r, mv->levelSize(0)), r, window);
      sep = ",";
    }
  }
  std::printf("\n]}\n");
  return 0;
}

int checkerboard(const std::string& fixed, const std::string& moving, const cv::Mat& m, const cv::Rect& box, double ds,
                 const std::string& out) {
  cv::Mat board = wsi::renderWarped(*wsi::openSlide(fixed), wsi::identity(), ds, box);
  const cv::Mat w = wsi::renderWarped(*wsi::openSlide(moving), toTransform(m), ds, box);
  const int cell = std::max(16, std::min(board.cols, board.rows) / 8);
  for (int y = 0; y < board.rows; ++y)
    for (int x = 0; x < board.cols; ++x)
      if (((x / cell) + (y / cell)) % 2) board.at<cv::Vec3b>(y, x) = w.at<cv::Vec3b>(y, x);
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

int rotateCrop(const std::string& slide, double angleDeg, double keep, const std::string& out) {
  if (!(keep > 0.1 && keep <= 1.0)) throw std::runtime_error("rotate-crop: KEEP must be in (0.1, 1]");
  const wsi::SlidePtr s = wsi::openSlide(slide);
  const cv::Mat img = s->readRegionAt(1.0, cv::Rect(cv::Point(0, 0), s->levelSize(0)));
  std::vector<uchar> ch[3];
  for (int y : {0, img.rows - 1})
    for (int x = 0; x < img.cols; ++x)
      for (int c = 0; c < 3; ++c) ch[c].push_back(img.at<cv::Vec3b>(y, x)[c]);
  cv::Scalar glass;
  for (int c = 0; c < 3; ++c) {
    std::nth_element(ch[c].begin(), ch[c].begin() + std::ptrdiff_t(ch[c].size() / 2), ch[c].end());
    glass[c] = ch[c][ch[c].size() / 2];
  }
  // Pixel centres: the centre of a W-px image is (W - 1) / 2.
  const cv::Point2f centre(float(img.cols - 1) / 2.f, float(img.rows - 1) / 2.f);
  cv::Mat m = cv::getRotationMatrix2D(centre, angleDeg, 1.0);
  cv::Mat turned;
  cv::warpAffine(img, turned, m, img.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, glass);
  const int w = int(std::lround(img.cols * keep)), h = int(std::lround(img.rows * keep));
  const int x0 = (img.cols - w) / 2, y0 = (img.rows - h) / 2;
  m.at<double>(0, 2) -= x0;
  m.at<double>(1, 2) -= y0;
  cv::Mat bgr;
  cv::cvtColor(turned(cv::Rect(x0, y0, w, h)), bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(out, bgr)) throw std::runtime_error("cannot write " + out);
  std::printf("%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,0,0,1\n", m.at<double>(0, 0), m.at<double>(0, 1), m.at<double>(0, 2),
              m.at<double>(1, 0), m.at<double>(1, 1), m.at<double>(1, 2));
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
