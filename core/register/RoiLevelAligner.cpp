// One level of the regional registration: SIFT with spatial coordinates, best matches, rigid
// proposals from triples, selection by the ROI cost. (alignRoiLevel in RegionalSiftAligner.h)
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <opencv2/features2d.hpp>

#include "core/register/RegionalSiftAligner.h"
#include "core/register/RigidFit.h"
#include "core/register/RoiCost.h"
#include "core/register/WarpedRegion.h"

namespace wsi {
namespace {

struct Match {
  cv::Point2d fixed, moving;
  float distance;
};

// Ratio-tested nearest neighbours moving -> fixed on the extended descriptors; each fixed and
// moving keypoint used at most once; sorted by distance, at most `limit`.
std::vector<Match> bestMatches(const RoiImage& fixed, const RoiImage& moving, const RegionalParams& p, int limit) {
  std::vector<Match> out;
  if (fixed.descriptors.rows < 2 || moving.descriptors.rows < 1) return out;
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(moving.descriptors, fixed.descriptors, knn, 2);
  std::vector<cv::DMatch> good;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < p.ratioTest * m[1].distance) good.push_back(m[0]);
  std::sort(good.begin(), good.end(), [](const auto& a, const auto& b) { return a.distance < b.distance; });
  std::vector<char> usedFixed(fixed.keypoints.size(), 0);
  for (const auto& m : good) {
    if (usedFixed[m.trainIdx]) continue;
    const cv::Point2d pf = fixed.keypoints[m.trainIdx].pt, pm = moving.keypoints[m.queryIdx].pt;
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const Match& o) {
      return cv::norm(o.fixed - pf) < 1.0 || cv::norm(o.moving - pm) < 1.0;
    });
    if (duplicate) continue;
    usedFixed[m.trainIdx] = 1;
    out.push_back({pf, pm, m.distance});
    if (int(out.size()) >= limit) break;
  }
  return out;
}

std::vector<Transform> proposalsFrom(const std::vector<Match>& matches, const RegionalParams& p) {
  std::vector<Transform> out;
  const bool withScale = p.fit == FitModel::Similarity;
  for (const auto& t : allTriples(int(matches.size()))) {
    std::vector<cv::Point2d> from, to;
    for (int i : t) from.push_back(matches[i].moving), to.push_back(matches[i].fixed);
    if (auto fit = fitRigid(from, to, withScale)) out.push_back(*fit);
  }
  return out;
}

// Least-squares refit of the chosen proposal on every match it explains within `tolerance` px
// (a local-optimisation step on top of the paper's triple selection).
std::optional<Transform> refitOnInliers(const Transform& chosen, const std::vector<Match>& all, double tolerance,
                                        bool withScale) {
  std::vector<cv::Point2d> from, to;
  for (const auto& m : all)
    if (cv::norm(apply(chosen, m.moving) - m.fixed) < tolerance) from.push_back(m.moving), to.push_back(m.fixed);
  if (from.size() < 4) return std::nullopt;
  return fitRigid(from, to, withScale);
}

}  // namespace

LevelResult alignRoiLevel(const cv::Mat& fixedRgb, const cv::Mat& movingRgb, const RegionalParams& params,
                          Progress& progress) {
  RoiImage fixed, moving;
  cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i)
      (i == 0 ? fixed : moving) = describeRoi(i == 0 ? fixedRgb : movingRgb, params);
  });
  progress.check();
  return alignRoiLevel(fixed, moving, params, progress);
}

LevelResult alignRoiLevel(const RoiImage& ff, const RoiImage& fm, const RegionalParams& params, Progress& progress) {
  LevelResult r;
  r.keypointsFixed = int(ff.keypoints.size());
  r.keypointsMoving = int(fm.keypoints.size());
  const std::vector<Match> all = bestMatches(ff, fm, params, params.refineInliers ? 500 : params.maxMatches);
  const std::vector<Match> matches(all.begin(), all.begin() + std::min<size_t>(all.size(), params.maxMatches));
  r.matches = int(matches.size());

  const RoiCost cost(ff, fm, params);
  r.costBefore = r.costAfter = cost.evaluate(Transform::Identity());
  if (r.matches < params.minMatches) {
    r.status = StageStatus::Fallback;
    r.message = "too few matches (" + std::to_string(r.matches) + ")";
    r.issue = LevelIssue::FewMatches;
    r.sharpness = cost.sharpness(Transform::Identity());
    return r;
  }
  const std::vector<Transform> proposals = proposalsFrom(matches, params);
  r.proposals = int(proposals.size());
  const Selection sel = cost.select(proposals, progress);
  r.agreement = sel.agreement;
  if (sel.index >= 0) {
    r.chosen = sel.index;
    r.costAfter = sel.cost;
    r.estimate = proposals[sel.index];
    if (params.refineInliers) {
      const auto refit = refitOnInliers(r.estimate, all, params.inlierTolerancePx, params.fit == FitModel::Similarity);
      if (refit && cost.evaluate(*refit) <= r.costAfter * 1.02 + 1e-9) {
        r.estimate = *refit;
        r.costAfter = std::min(r.costAfter, cost.evaluate(*refit));
      }
    }
  }
  r.sharpness = cost.sharpness(r.estimate);
  if (sel.rejectedJump) {
    r.status = StageStatus::Fallback;
    r.message = "best proposal jumped too far; incoming estimate kept";
    r.issue = LevelIssue::JumpRejected;
  }
  return r;
}

}  // namespace wsi
