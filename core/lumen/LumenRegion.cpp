#include "core/lumen/LumenRegion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/lumen/LumenShape.h"

namespace wsi {
namespace {

class Components {
 public:
  explicit Components(const cv::Mat& region) {
    m_n = cv::connectedComponentsWithStats(region, m_labels, m_stats, m_centroids, 4, CV_32S);
  }
  int count() const { return m_n; }
  const cv::Mat& labels() const { return m_labels; }
  double rawArea(int l) const { return m_stats.at<int>(l, cv::CC_STAT_AREA); }
  cv::Rect box(int l) const {
    return {m_stats.at<int>(l, cv::CC_STAT_LEFT), m_stats.at<int>(l, cv::CC_STAT_TOP),
            m_stats.at<int>(l, cv::CC_STAT_WIDTH), m_stats.at<int>(l, cv::CC_STAT_HEIGHT)};
  }
  // Component l with its holes filled, inside its bounding box (a hole cannot reach outside it).
  cv::Mat filledInBox(int l) const { return fillHoles(m_labels(box(l)) == l); }
  cv::Mat full(int l, const cv::Mat& inBox) const {
    cv::Mat m = cv::Mat::zeros(m_labels.size(), CV_8UC1);
    inBox.copyTo(m(box(l)));
    return m;
  }

 private:
  int m_n = 0;
  cv::Mat m_labels, m_stats, m_centroids;
};

std::optional<LumenRegion> byOverlap(const Components& cs, const RegionRules& r) {
  std::vector<double> touching(size_t(cs.count()), 0);
  const cv::Mat& labels = cs.labels();
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (r.prior.at<uchar>(y, x)) touching[size_t(labels.at<int>(y, x))] += 1;
  int best = -1;
  double bestIou = r.minOverlap;
  cv::Mat bestFilled;
  for (int l = 1; l < cs.count(); ++l) {
    if (touching[size_t(l)] == 0) continue;
    const cv::Mat filled = cs.filledInBox(l);
    const double area = cv::countNonZero(filled);
    if (area < r.minArea || area > r.maxArea) continue;
    const double inter = cv::countNonZero(filled & r.prior(cs.box(l)));
    const double iou = inter / (r.priorArea + area - inter);
    if (iou >= bestIou) bestIou = iou, best = l, bestFilled = filled;
  }
  if (best < 0) return std::nullopt;
  return LumenRegion{cs.full(best, bestFilled), "overlap"};
}

struct Enclosing {
  int label = -1;
  double area = std::numeric_limits<double>::infinity();
  cv::Mat filled;
};

// The smallest filled component that contains the seed.
Enclosing innermostAround(const Components& cs, cv::Point s) {
  Enclosing e;
  for (int l = 1; l < cs.count(); ++l) {
    const cv::Rect b = cs.box(l);
    if (!b.contains(s)) continue;
    const cv::Mat filled = cs.filledInBox(l);
    if (!filled.at<uchar>(s - b.tl())) continue;
    const double area = cv::countNonZero(filled);
    if (area < e.area) e = {l, area, filled};
  }
  return e;
}

// Each component's distance from the seed (its nearest pixel; only pixels in `within` count when
// it is not empty); infinity for a component with none.
std::vector<double> seedDistances(const Components& cs, cv::Point2d seed, const cv::Mat& within = cv::Mat()) {
  std::vector<double> d(size_t(cs.count()), std::numeric_limits<double>::infinity());
  const cv::Mat& labels = cs.labels();
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0 && (within.empty() || within.at<uchar>(y, x)))
        d[size_t(l)] = std::min(d[size_t(l)], std::hypot(x - seed.x, y - seed.y));
    }
  return d;
}

// The component nearest the seed (within maxSeedDistance), among those with a pixel in `within`
// (all when empty).
std::optional<LumenRegion> nearest(const Components& cs, const RegionRules& r, const cv::Mat& within = cv::Mat()) {
  const std::vector<double> d = seedDistances(cs, r.seed, within);
  int best = -1;
  double bestD = r.maxSeedDistance;
  for (int l = 1; l < cs.count(); ++l)
    if (cs.rawArea(l) <= r.maxArea && d[size_t(l)] < bestD) bestD = d[size_t(l)], best = l;
  if (best < 0) return std::nullopt;
  const cv::Mat filled = cs.filledInBox(best);
  const double area = cv::countNonZero(filled);
  if (area < r.minArea || area > r.maxArea) return std::nullopt;
  return LumenRegion{cs.full(best, filled), "nearest"};
}

// The region of the prior's size nearest the seed (within maxSeedDistance of its nearest pixel).
std::optional<LumenRegion> movedLikePrior(const Components& cs, const RegionRules& r) {
  const std::vector<double> d = seedDistances(cs, r.seed);
  std::vector<int> order;
  for (int l = 1; l < cs.count(); ++l)
    if (d[size_t(l)] <= r.maxSeedDistance && cs.rawArea(l) <= r.priorArea * r.priorAreaRatio) order.push_back(l);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return d[size_t(a)] < d[size_t(b)]; });
  for (int l : order) {
    const cv::Mat filled = cs.filledInBox(l);
    const double area = cv::countNonZero(filled);
    if (area >= r.minArea && area <= r.maxArea && withinAreaRatio(area / r.priorArea, r.priorAreaRatio))
      return LumenRegion{cs.full(l, filled), "moved"};
  }
  return std::nullopt;
}

// The hole of the enclosing region `e` that holds the seed `s` (full size).
cv::Mat holeAround(const Components& cs, const Enclosing& e, cv::Point s) {
  const cv::Mat filled = cs.full(e.label, e.filled);
  cv::Mat hole = filled & (cs.labels() != e.label);
  cv::Mat reached = cv::Mat::zeros(hole.rows + 2, hole.cols + 2, CV_8UC1);
  cv::floodFill(hole, reached, s, cv::Scalar(255), nullptr, cv::Scalar(), cv::Scalar(),
                4 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
  return reached(cv::Rect(1, 1, hole.cols, hole.rows)).clone();
}

}  // namespace

std::optional<LumenRegion> chooseRegion(const cv::Mat& region, const RegionRules& r) {
  const Components cs(region);
  if (r.priorArea > 0)
    if (std::optional<LumenRegion> o = byOverlap(cs, r)) return o;
  const cv::Point s(std::clamp(int(std::lround(r.seed.x)), 0, region.cols - 1),
                    std::clamp(int(std::lround(r.seed.y)), 0, region.rows - 1));
  const Enclosing e = innermostAround(cs, s);
  // Only where the seed's region has grown far past the prior (a leak): a lumen
  // that merely changed size is still the one at the seed.
  const double grown = r.priorArea * r.priorAreaRatio * r.priorAreaRatio;
  if (r.priorArea > 0 && e.label > 0 && e.area > grown)
    if (std::optional<LumenRegion> m = movedLikePrior(cs, r)) return m;
  if (e.label > 0 && e.area > r.maxArea) {
    // Too large. The seed on it, or in a hole with no region of its own (content in a leaking
    // lumen): a leak, nothing here. In a hole that holds other regions (the seed on a vessel wall
    // that the tissue encloses): the nearest of those.
    if (cs.labels().at<int>(s) == e.label) return std::nullopt;
    return nearest(cs, r, holeAround(cs, e, s));
  }
  if (e.label > 0 && e.area >= r.minArea) return LumenRegion{cs.full(e.label, e.filled), "seed"};
  return nearest(cs, r);
}

}  // namespace wsi
