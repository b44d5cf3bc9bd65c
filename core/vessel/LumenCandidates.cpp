#include "core/vessel/LumenCandidates.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/lumen/LumenShape.h"
#include "core/stain/StainSeparation.h"

namespace wsi {
namespace {

constexpr double kPi = 3.14159265358979323846;

double percentile(std::vector<float> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

std::vector<float> values(const cv::Mat& img, const cv::Mat& mask) {
  std::vector<float> out;
  for (int y = 0; y < img.rows; ++y) {
    const float* p = img.ptr<float>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < img.cols; ++x)
      if (m[x]) out.push_back(p[x]);
  }
  return out;
}

// Glass: the 2nd percentile of the smoothed OD; tissue: the median of what lies clearly above it;
// dense: its 95th percentile (stained walls, nuclei).
void odLevels(const cv::Mat& od, double& glass, double& tissue, double& dense) {
  std::vector<float> all(od.begin<float>(), od.end<float>());
  glass = percentile(all, 0.02);
  std::vector<float> above;
  for (float v : all)
    if (v > glass + 0.03) above.push_back(v);
  tissue = above.empty() ? glass + 0.1 : percentile(above, 0.5);
  dense = above.empty() ? tissue + 0.1 : percentile(above, 0.95);
}

double hullAspect(const cv::Mat& hull) {
  const cv::Moments m = cv::moments(hull, true);
  if (m.m00 <= 0) return 0;
  const double a = m.mu20 / m.m00, b = m.mu02 / m.m00, c = m.mu11 / m.m00;
  const double d = std::sqrt(4 * c * c + (a - b) * (a - b));
  const double l1 = (a + b + d) / 2, l2 = (a + b - d) / 2;
  return l1 > 0 ? std::sqrt(std::max(l2, 0.0) / l1) : 0;
}

// Perimeter of the outline over that of the outline smoothed by a Gaussian of `sigma` points.
double jaggedness(const std::vector<cv::Point>& c, double sigma) {
  const int n = int(c.size()), k = int(3 * sigma);
  if (n < 8) return 1;
  std::vector<double> w(size_t(2 * k + 1));
  double ws = 0;
  for (int i = -k; i <= k; ++i) ws += w[size_t(i + k)] = std::exp(-0.5 * (i / sigma) * (i / sigma));
  std::vector<cv::Point2d> s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    cv::Point2d sum(0, 0);
    for (int j = -k; j <= k; ++j) sum += w[size_t(j + k)] * cv::Point2d(c[size_t(((i + j) % n + n) % n)]);
    s[size_t(i)] = sum / ws;
  }
  double raw = 0, smooth = 0;
  for (int i = 0; i < n; ++i) {
    raw += cv::norm(cv::Point2d(c[size_t(i)] - c[size_t((i + 1) % n)]));
    smooth += cv::norm(s[size_t(i)] - s[size_t((i + 1) % n)]);
  }
  return smooth > 0 ? raw / smooth : 1;
}

struct Levels {
  double glass, tissue, dense;
};

// The measurements of one region `region` (CV_8U in `win` coordinates of the full image); `pale`
// the whole image's pale mask (what is not pale inside the lumen is content).
LumenCandidate measure(const cv::Mat& od, const cv::Mat& pale, const cv::Rect& win, const cv::Mat& region,
                       const Levels& lv) {
  LumenCandidate c;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(region.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const auto outline = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  std::vector<cv::Point> hullPts;
  cv::convexHull(*outline, hullPts);
  cv::Mat hull(region.size(), CV_8U, cv::Scalar(0));
  cv::fillConvexPoly(hull, hullPts, cv::Scalar(255));
  hull |= region;
  const double hullArea = cv::countNonZero(hull);
  c.area = cv::countNonZero(region);
  c.radius = std::sqrt(hullArea / kPi);
  c.solidity = c.area / std::max(hullArea, 1.0);
  const cv::Moments m = cv::moments(hull, true);
  c.centre = {win.x + m.m10 / m.m00, win.y + m.m01 / m.m00};
  c.aspect = hullAspect(hull);
  const cv::Mat o = od(win);
  const int w = std::max(2, int(std::lround(0.35 * c.radius)));
  cv::Mat d1, d2;
  cv::dilate(hull, d1, disk(w));
  cv::dilate(hull, d2, disk(3 * w));
  const double wall = cv::mean(o, d1 & ~hull)[0], around = cv::mean(o, d2 & ~d1)[0];
  c.wallContrast = (wall - lv.glass) / std::max(around - lv.glass, 1e-3);
  c.depth = (lv.tissue - percentile(values(o, region), 0.1)) / std::max(lv.tissue - lv.glass, 1e-3);
  c.jaggedness = jaggedness(*outline, std::max(2.0, 0.25 * std::sqrt(c.area / kPi)));
  cv::Mat core;
  cv::erode(hull & ~pale(win), core, disk(std::max(1, int(std::lround(0.15 * c.radius)))));
  c.content = cv::countNonZero(core) / std::max(hullArea, 1.0);
  return c;
}

// The regions of {od < threshold} that do not reach the image's edge, of plausible size, each with
// its holes filled when `fill` (what a rim below the threshold encloses — red cells, debris — is
// lumen), measured and appended to `out`. A channel narrower than 3 px through the wall is cut first
// (an opening) when `fill`.
void addRegions(const cv::Mat& od, const cv::Mat& pale, double threshold, bool fill, const CandidateOptions& options,
                const Levels& lv, std::vector<LumenCandidate>& out) {
  cv::Mat below = od < threshold;
  if (fill) cv::morphologyEx(below, below, cv::MORPH_OPEN, disk(1));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(below, labels, stats, centroids, 8, CV_32S);
  const double minArea = 0.5 * kPi * options.minRadius * options.minRadius;
  const double maxArea = kPi * options.maxRadius * options.maxRadius;
  for (int l = 1; l < n; ++l) {
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    if (box.x == 0 || box.y == 0 || box.br().x == below.cols || box.br().y == below.rows) continue;  // not enclosed
    if (double(box.area()) < minArea || stats.at<int>(l, cv::CC_STAT_AREA) > maxArea) continue;
    const double radius = 0.5 * std::sqrt(double(box.area()));
    const int pad = 3 * (std::max(4, int(0.6 * radius)) + 2);
    const cv::Rect win = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
                         cv::Rect(0, 0, below.cols, below.rows);
    cv::Mat region = labels(win) == l;
    if (fill) region = fillHoles(region);
    const double area = cv::countNonZero(region);
    if (area < minArea || area > maxArea) continue;
    out.push_back(measure(od, pale, win, region, lv));
    out.back().enclosed = fill;
  }
}

}  // namespace

std::vector<LumenCandidate> findLumenCandidates(const cv::Mat& rgb, const CandidateOptions& options, double* glassOut,
                                                double* tissueOut) {
  cv::Mat od;
  cv::GaussianBlur(meanOpticalDensity(rgb), od, cv::Size(), 1.0);
  Levels lv{};
  odLevels(od, lv.glass, lv.tissue, lv.dense);
  if (glassOut) *glassOut = lv.glass;
  if (tissueOut) *tissueOut = lv.tissue;
  const double paleLevel = lv.glass + options.paleFraction * (lv.tissue - lv.glass);
  const cv::Mat pale = od < paleLevel;
  std::vector<LumenCandidate> out;
  addRegions(od, pale, paleLevel, false, options, lv, out);
  // Lumens full of content are not pale; a wall denser than the tissue around encloses them. So also
  // the regions enclosed at levels between the tissue's median and its dense tail.
  for (int k = 1; k <= options.enclosedLevels; ++k)
    addRegions(od, pale, lv.tissue + (lv.dense - lv.tissue) * k / (options.enclosedLevels + 1.0), true, options, lv,
               out);
  return out;
}

}  // namespace wsi
