#include "core/register/RoiCost.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace wsi {

RoiCost::RoiCost(const cv::Mat& fixedGrey8, const cv::Mat& movingGrey8, const RegionalParams& params)
    : m_params(params) {
  init(fixedGrey8, movingGrey8, fixedGrey8 < params.tissueThreshold, movingGrey8 < params.tissueThreshold);
}

RoiCost::RoiCost(const RoiImage& fixed, const RoiImage& moving, const RegionalParams& params) : m_params(params) {
  init(fixed.grey, moving.grey, fixed.tissue, moving.tissue);
}

void RoiCost::init(const cv::Mat& fixedGrey8, const cv::Mat& movingGrey8, const cv::Mat& fixedTissue,
                   const cv::Mat& movingTissue) {
  const RegionalParams& params = m_params;
  m_roiSize = fixedGrey8.size();
  const bool metric = params.cost == RegionalCost::Mi || params.cost == RegionalCost::Ngf;
  m_scale = std::min(1.0, double(params.costMaxSide) / std::max(m_roiSize.width, m_roiSize.height));
  cv::Mat f = fixedGrey8, m = movingGrey8, ft = fixedTissue, mt = movingTissue;
  if (m_scale < 1.0) {
    cv::resize(fixedGrey8, f, cv::Size(), m_scale, m_scale, cv::INTER_AREA);
    cv::resize(movingGrey8, m, f.size(), 0, 0, cv::INTER_AREA);
    if (metric) {
      cv::resize(fixedTissue, ft, f.size(), 0, 0, cv::INTER_AREA);
      cv::resize(movingTissue, mt, f.size(), 0, 0, cv::INTER_AREA);
      ft = ft > 127, mt = mt > 127;
    }
  }
  m_fixed = f;
  m_moving = m;
  m_fixedTissue = metric ? ft : m_fixed < params.tissueThreshold;
  if (metric) {
    cv::Mat a, b;
    f.convertTo(a, CV_32F, -1.0, 255.0);  // stain amount-like: glass 0
    m.convertTo(b, CV_32F, -1.0, 255.0);
    m_metric = makePoseMetric(params.cost == RegionalCost::Mi ? PoseMetricKind::Mi : PoseMetricKind::Ngf, a, ft, b, mt,
                              1.0, 0.3, params.costSamples);
  }
}

double RoiCost::centreShift(const Transform& t) const {
  const cv::Point2d c(m_roiSize.width / 2.0, m_roiSize.height / 2.0);
  return cv::norm(apply(t, c) - c);
}

// The cost images are the ROI resized by m_scale: a level 1/m_scale px coarser (pixel centres as
// cv::resize maps them).
Transform RoiCost::toCostPx(const Transform& t) const { return level0ToLevel(t, 1.0 / m_scale); }

double RoiCost::evaluate(const Transform& t) const { return imageCost(t) + m_params.distancePenalty * centreShift(t); }

double RoiCost::imageCost(const Transform& t) const { return evaluateScaled(toCostPx(t)); }

// The cost without the distance penalty, `t` in px of the resampled cost images.
double RoiCost::evaluateScaled(const Transform& t) const {
  if (m_metric) return -m_metric->score(t);
  cv::Mat warped;
  // Outside the moving ROI is white, so it never counts as tissue.
  cv::warpAffine(m_moving, warped, toCvAffine(t), m_fixed.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(255));
  if (m_params.cost == RegionalCost::Ssd) return cv::norm(warped, m_fixed, cv::NORM_L2SQR) / double(m_fixed.total());
  // Mean squared difference of the z-scored images over the common tissue, from the moments in one
  // pass (it is evaluated for every proposal): with population standard deviations s_a, s_b it is
  // var_a/s_a² + var_b/s_b² − 2·cov/(s_a·s_b), i.e. 2(1 − Pearson r) unless a deviation is clamped.
  // Integer sums per row (exact; the compiler vectorises the branch-free loop).
  const int below = int(std::ceil(m_params.tissueThreshold));  // b < threshold for 8-bit b
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int y = 0; y < m_fixed.rows; ++y) {
    const uchar* a = m_fixed.ptr<uchar>(y);
    const uchar* b = warped.ptr<uchar>(y);
    const uchar* tissue = m_fixedTissue.ptr<uchar>(y);
    int rn = 0, ra = 0, rb = 0, raa = 0, rbb = 0, rab = 0;  // < 2^31 for rows up to 33000 px
    for (int x = 0; x < m_fixed.cols; ++x) {
      const int w = (tissue[x] != 0) & (b[x] < below);
      const int wa = w * a[x], wb = w * b[x];
      rn += w, ra += wa, rb += wb, raa += wa * a[x], rbb += wb * b[x], rab += wa * b[x];
    }
    n += rn, sa += ra, sb += rb, saa += raa, sbb += rbb, sab += rab;
  }
  if (n < 0.1 * double(m_fixed.total())) return std::numeric_limits<double>::infinity();
  const double ma = sa / n, mb = sb / n;
  const double va = std::max(0.0, saa / n - ma * ma), vb = std::max(0.0, sbb / n - mb * mb), cov = sab / n - ma * mb;
  const double da = std::max(std::sqrt(va), 1e-3), db = std::max(std::sqrt(vb), 1e-3);
  return std::max(0.0, va / (da * da) + vb / (db * db) - 2 * cov / (da * db));
}

double RoiCost::sharpness(const Transform& t) const {
  const double side = std::max(m_roiSize.width, m_roiSize.height), d = std::max(1.0, 0.015 * side);
  const cv::Point2d c(m_roiSize.width / 2.0, m_roiSize.height / 2.0);
  const double turn = d / (0.5 * side);
  const Transform nudges[] = {rigid(0, d, 0),
                              rigid(0, -d, 0),
                              rigid(0, 0, d),
                              rigid(0, 0, -d),
                              rigidAbout(turn, c.x, c.y, 0, 0),
                              rigidAbout(-turn, c.x, c.y, 0, 0)};
  const double at = evaluateScaled(toCostPx(t));
  double around = 0;
  for (const Transform& n : nudges) around += evaluateScaled(toCostPx(n * t));
  around /= std::size(nudges);
  if (!std::isfinite(at) || !std::isfinite(around)) return 0;
  return (around - at) / std::max(std::abs(around), 1e-9);
}

// Proposals that move every ROI corner by less than this many px relative to an earlier one share
// its cost: with good matches most of the 56 triples give the same transform.
constexpr double kSameProposalPx = 0.25;

double RoiCost::cornerDistance(const Transform& a, const Transform& b) const {
  double d = 0;
  for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(m_roiSize.width, 0), cv::Point2d(0, m_roiSize.height),
                              cv::Point2d(m_roiSize.width, m_roiSize.height)})
    d = std::max(d, cv::norm(apply(a, c) - apply(b, c)));
  return d;
}

Selection RoiCost::select(const std::vector<Transform>& proposals, Progress& progress) const {
  std::vector<int> representative(proposals.size());
  std::vector<int> distinct;
  for (size_t i = 0; i < proposals.size(); ++i) {
    representative[i] = int(i);
    for (int j : distinct)
      if (cornerDistance(proposals[i], proposals[j]) < kSameProposalPx) {
        representative[i] = j;
        break;
      }
    if (representative[i] == int(i)) distinct.push_back(int(i));
  }
  std::vector<double> costs(proposals.size());
  cv::parallel_for_(cv::Range(0, int(distinct.size())), [&](const cv::Range& r) {
    for (int k = r.start; k < r.end; ++k) costs[distinct[k]] = evaluate(proposals[distinct[k]]);
  });
  for (size_t i = 0; i < proposals.size(); ++i) costs[i] = costs[representative[i]];
  progress.check();
  const double maxJump = m_params.maxJumpFraction * std::min(m_roiSize.width, m_roiSize.height);
  Selection s;
  s.cost = evaluate(Transform::Identity());
  double bestAny = s.cost;
  for (size_t i = 0; i < proposals.size(); ++i) {
    bestAny = std::min(bestAny, costs[i]);
    if (costs[i] < s.cost && centreShift(proposals[i]) <= maxJump) s.index = int(i), s.cost = costs[i];
  }
  s.rejectedJump = bestAny < s.cost;
  if (proposals.empty()) return s;
  const Transform chosen = s.index >= 0 ? proposals[s.index] : Transform::Identity();
  const cv::Point2d c(m_roiSize.width / 2.0, m_roiSize.height / 2.0);
  int agree = 0;
  for (const auto& p : proposals) agree += cv::norm(apply(p, c) - apply(chosen, c)) < 2.0;
  s.agreement = double(agree) / double(proposals.size());
  return s;
}

}  // namespace wsi
