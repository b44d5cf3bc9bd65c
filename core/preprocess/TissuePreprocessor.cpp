#include "core/preprocess/TissuePreprocessor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

using check::num;

std::vector<std::string> PreprocessParams::validate() const {
  std::vector<std::string> p;
  check::atLeast(p, "referenceSide", referenceSide, 16);
  check::above(p, "sigmaPx", sigmaPx, 0.0);
  check::atLeast(p, "diskRadiusPx", diskRadiusPx, 0.0);
  check::range(p, "keepAreaFraction", keepAreaFraction, 0.0, 1.0);
  check::range(p, "minAreaFraction", minAreaFraction, 0.0, 1.0, check::Ends::OpenHigh);
  check::zeroOrAtLeast(p, "workMaxSide", workMaxSide, 64);
  return p;
}

namespace {

// 255 where the distance from the nearest zero pixel of `src` is > r (or <= r when `within`).
cv::Mat distanceThreshold(const cv::Mat& src, double r, bool within) {
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat out;
  cv::compare(dist, r, out, within ? cv::CMP_LE : cv::CMP_GT);
  return out;
}

cv::Mat dilateDisk(const cv::Mat& mask, double r) {
  if (cv::countNonZero(mask) == 0) return cv::Mat::zeros(mask.size(), CV_8U);
  cv::Mat inv;
  cv::bitwise_not(mask, inv);  // mask pixels become the zeros we measure the distance to
  return distanceThreshold(inv, r + 0.5, true);
}

// Outside the image counts as foreground, as in cv::erode's default border.
cv::Mat erodeDisk(const cv::Mat& mask, double r) { return distanceThreshold(mask, r + 0.5, false); }

struct Candidate {
  int index = -1;
  double area = 0, score = 0;
};

std::vector<Candidate> scoreContours(const std::vector<std::vector<cv::Point>>& contours, cv::Size size,
                                     const PreprocessParams& params) {
  const double imageArea = double(size.area());
  const cv::Point2d centre((size.width - 1) / 2.0, (size.height - 1) / 2.0);
  const double halfDiag = 0.5 * std::hypot(size.width, size.height);
  std::vector<Candidate> out;
  for (int i = 0; i < int(contours.size()); ++i) {
    const cv::Moments m = cv::moments(contours[i]);
    const double area = m.m00;
    if (area <= 0 || area < params.minAreaFraction * imageArea) continue;
    const double d = std::hypot(m.m10 / area - centre.x, m.m01 / area - centre.y) / halfDiag;
    out.push_back({i, area, area / (1.0 + 4.0 * d * d)});
  }
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  return out;
}

cv::Mat toGrey(const cv::Mat& image) {
  if (image.empty()) throw UsageError("preprocess", "empty image");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw UsageError("preprocess", "expected an 8-bit RGB or grey image");
  if (image.channels() == 1) return image.clone();
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

}  // namespace

cv::Mat closeWithDisk(const cv::Mat& mask, double radius) {
  if (radius <= 0) return mask.clone();
  return erodeDisk(dilateDisk(mask, radius), radius);
}

cv::Mat openWithDisk(const cv::Mat& mask, double radius) {
  if (radius <= 0) return mask.clone();
  return dilateDisk(erodeDisk(mask, radius), radius);
}

namespace {

// Smoothing, threshold at the mean, closing then opening, on a grey image at most workMaxSide long.
cv::Mat roughTissue(const cv::Mat& grey, const PreprocessParams& params) {
  const int side = std::max(grey.cols, grey.rows);
  const double work = params.workMaxSide > 0 && side > params.workMaxSide ? double(params.workMaxSide) / side : 1.0;
  cv::Mat small = grey;
  if (work < 1) cv::resize(grey, small, cv::Size(), work, work, cv::INTER_AREA);
  const double scale = work * side / params.referenceSide;  // reference px -> work px
  cv::Mat smooth;
  const double sigma = std::max(0.5, params.sigmaPx * scale);
  cv::GaussianBlur(small, smooth, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
  cv::Mat dark;
  cv::compare(smooth, cv::mean(smooth)[0], dark, cv::CMP_LT);
  const double radius = params.diskRadiusPx * scale;
  cv::Mat opened = openWithDisk(closeWithDisk(dark, radius), radius);
  if (work < 1) {
    cv::Mat up;
    cv::resize(opened, up, grey.size(), 0, 0, cv::INTER_LINEAR);
    cv::compare(up, 127, opened, cv::CMP_GT);
  }
  return opened;
}

}  // namespace

PreprocessResult preprocessTissue(const cv::Mat& rgb, const PreprocessParams& params) {
  const cv::Mat grey = toGrey(rgb);
  PreprocessResult r;
  const cv::Mat opened = roughTissue(grey, params);

  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(opened, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const std::vector<Candidate> cand = scoreContours(contours, grey.size(), params);
  if (cand.empty()) {
    r.status = StageStatus::Failed;
    r.message = "no tissue found (no dark region of at least " + num(params.minAreaFraction * 100) + "% of the image)";
    return r;
  }
  std::vector<std::vector<cv::Point>> kept{contours[cand[0].index]};
  std::vector<cv::Point> all = contours[cand[0].index];
  for (size_t i = 1; i < cand.size(); ++i) {
    if (cand[i].area <= params.keepAreaFraction * grey.size().area()) continue;
    kept.push_back(contours[cand[i].index]);
    all.insert(all.end(), kept.back().begin(), kept.back().end());
  }
  r.contoursKept = int(kept.size());
  r.tissueMask = cv::Mat::zeros(grey.size(), CV_8U);
  cv::drawContours(r.tissueMask, kept, -1, cv::Scalar(255), cv::FILLED);
  std::vector<cv::Point> hull;
  cv::convexHull(all, hull);
  r.hullMask = cv::Mat::zeros(grey.size(), CV_8U);
  cv::fillConvexPoly(r.hullMask, hull, cv::Scalar(255));
  r.cleanedRgb = cv::Mat(rgb.size(), rgb.type(), cv::Scalar::all(255));
  rgb.copyTo(r.cleanedRgb, r.hullMask);
  return r;
}

}  // namespace wsi
