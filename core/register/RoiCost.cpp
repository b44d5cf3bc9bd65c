#include "core/register/RoiCost.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace wsi {

RoiCost::RoiCost(const cv::Mat& fixedGrey8, const cv::Mat& movingGrey8, const RegionalParams& params)
    : m_params(params) {
  m_roiSize = fixedGrey8.size();
  m_scale = std::min(1.0, double(params.costMaxSide) / std::max(m_roiSize.width, m_roiSize.height));
  cv::Mat f = fixedGrey8, m = movingGrey8;
  if (m_scale < 1.0) {
    cv::resize(fixedGrey8, f, cv::Size(), m_scale, m_scale, cv::INTER_AREA);
    cv::resize(movingGrey8, m, f.size(), 0, 0, cv::INTER_AREA);
  }
  f.convertTo(m_fixed, CV_32F);
  m.convertTo(m_moving, CV_32F);
  m_fixedTissue = m_fixed < float(params.tissueThreshold);
}

double RoiCost::centreShift(const Transform& t) const {
  const cv::Point2d c(m_roiSize.width / 2.0, m_roiSize.height / 2.0);
  return cv::norm(apply(t, c) - c);
}

double RoiCost::evaluate(const Transform& t) const {
  // ROI px -> cost-image px, pixel centres as cv::resize maps them: c = (p + 0.5)·s − 0.5.
  Transform s = Transform::Identity();
  s(0, 0) = s(1, 1) = m_scale;
  s(0, 2) = s(1, 2) = 0.5 * m_scale - 0.5;
  return evaluateScaled(s * t * s.inverse()) + m_params.distancePenalty * centreShift(t);
}

// The cost without the distance penalty, `t` in px of the resampled cost images.
double RoiCost::evaluateScaled(const Transform& t) const {
  cv::Mat warped;
  // Outside the moving ROI is white, so it never counts as tissue.
  cv::warpAffine(m_moving, warped, toCvAffine(t), m_fixed.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(255));
  if (m_params.cost == "ssd") {
    cv::Mat d = warped - m_fixed;
    return d.dot(d) / double(d.total());
  }
  const cv::Mat valid = m_fixedTissue & (warped < float(m_params.tissueThreshold));
  const int n = cv::countNonZero(valid);
  if (n < 0.1 * double(m_fixed.total())) return std::numeric_limits<double>::infinity();
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(m_fixed, ma, sa, valid);
  cv::meanStdDev(warped, mb, sb, valid);
  cv::Mat za = (m_fixed - ma[0]) / std::max(sa[0], 1e-3);
  cv::Mat zb = (warped - mb[0]) / std::max(sb[0], 1e-3);
  cv::Mat d = za - zb;
  d.setTo(0, ~valid);
  return d.dot(d) / n;
}

Selection RoiCost::select(const std::vector<Transform>& proposals, Progress& progress) const {
  std::vector<double> costs(proposals.size());
  cv::parallel_for_(cv::Range(0, int(proposals.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) costs[i] = evaluate(proposals[i]);
  });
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
