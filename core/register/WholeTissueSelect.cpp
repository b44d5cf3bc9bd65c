// Stage 2: the whole-tissue result of a pair (alignWholeTissue in WholeTissue.h).
//
// selection "shape": the paper's search on the segmented images, its best pose.
// selection "scored":
//   1. candidates: the shape search's best local minima, the same search on the stain images
//      (amount inside the density tissue mask) and on the edge-density images (texture), the
//      SIFT + RANSAC pose, and identity;
//   2. each is refined rigidly by the metric (refine.metric) on the coarsest pyramid level (in parallel);
//   3. the best goes on through the finer levels (rigid), then, when model = affine, coarse to fine
//      again as an affine map; an affine result that scores below the rigid one or scales the
//      tissue implausibly (an axis by < 0.8 or > 1.25) is dropped for the rigid one;
//   4. confidence = (s_best − s_rival) / s_best on the coarsest level, s_rival the best candidate
//      whose pose differs clearly (tissue centre > 5 % of its radius away or > 5° of rotation):
//      0 when another pose fits as well.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/SVD>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/register/PoseRefine.h"
#include "core/register/WholeTissue.h"
#include "core/register/WholeTissueCandidates.h"

namespace wsi {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Sections shrink, stretch and shear by a few per cent when cut and mounted, not by a fifth: an
// affine map scaling an axis beyond these bounds has locked onto something else.
bool plausibleAffine(const Transform& t) {
  const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(t.topLeftCorner<2, 2>()).singularValues();
  return t.topLeftCorner<2, 2>().determinant() > 0 && s.minCoeff() >= 0.8 && s.maxCoeff() <= 1.25;
}

WholeTissueResult failed(const std::string& message) {
  WholeTissueResult r;
  r.status = StageStatus::Failed;
  r.message = message;
  return r;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

cv::Mat masked(const cv::Mat& amount, const cv::Mat& mask) {
  cv::Mat out = cv::Mat::zeros(amount.size(), CV_32F);
  amount.copyTo(out, mask);
  return out;
}

// The tissue's centre (level-0 px of the moving slice) and RMS radius, for comparing poses.
struct TissueFrame {
  cv::Point2d centre;
  double radius = 1;
};

TissueFrame tissueFrame(const PreparedSlice& s) {
  const cv::Moments m = cv::moments(s.stainMask, true);
  TissueFrame f;
  if (m.m00 <= 0) return f;
  f.centre = apply(pixelScale(s.downsample), cv::Point2d(m.m10 / m.m00, m.m01 / m.m00));
  f.radius = std::max(1.0, std::sqrt((m.mu20 + m.mu02) / m.m00) * s.downsample);
  return f;
}

bool samePose(const Transform& a, const Transform& b, const TissueFrame& f) {
  const double shift = cv::norm(apply(a, f.centre) - apply(b, f.centre));
  double dAngle = std::abs(rotationAngle(a) - rotationAngle(b));
  dAngle = std::min(dAngle, 2 * M_PI - dAngle);
  return shift <= 0.05 * f.radius && dAngle <= 5 * kDeg;
}

std::vector<PoseCandidate> allCandidates(const PreparedSlice& fixed, const PreparedSlice& moving,
                                         const WholeTissueParams& params, Progress& progress) {
  std::vector<PoseCandidate> out{{Transform::Identity(), 1.0, "identity"}};
  auto add = [&](RotationSearch found, const char* path) {
    for (PoseCandidate& c : found.candidates) c.path = path, out.push_back(c);
  };
  if (!fixed.segmented.empty() && !moving.segmented.empty())
    add(searchRotations(fixed.segmented, fixed.downsample, moving.segmented, moving.downsample, params.search, false,
                        progress),
        "shape");
  WholeTissueSearchParams small = params.search;
  small.coarseMaxSide = params.candidateMaxSide;
  if (params.stainSearch)
    add(searchRotations(masked(fixed.stainAmount, fixed.stainMask), fixed.downsample,
                        masked(moving.stainAmount, moving.stainMask), moving.downsample, small, false, progress),
        "stain");
  if (params.textureSearch && !fixed.texture.empty() && !moving.texture.empty())
    add(searchRotations(fixed.texture, fixed.textureDownsample, moving.texture, moving.textureDownsample, small, false,
                        progress),
        "texture");
  if (params.featureSearch)
    for (const PoseCandidate& c : featureCandidates(fixed, moving, params.featureMinInliers)) out.push_back(c);
  return out;
}

WholeTissueResult selectByScore(const PreparedSlice& fixed, const PreparedSlice& moving,
                                const WholeTissueParams& params, Progress& progress) {
  const std::vector<PoseCandidate> cands = allCandidates(fixed, moving, params, progress);
  const PoseRefineParams& np = params.refine;
  const PosePyramid pf = makePosePyramid(fixed.stainAmount, fixed.stainMask, fixed.downsample, np);
  const PosePyramid pm = makePosePyramid(moving.stainAmount, moving.stainMask, moving.downsample, np);
  const PosePairScorer scorer(pf, pm, np);
  const int coarsest = scorer.levels() - 1;
  std::vector<ScoredPose> coarse(cands.size());
  cv::parallel_for_(cv::Range(0, int(cands.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end && !progress.cancelled(); ++i)
      coarse[size_t(i)] = scorer.refine(coarsest, cands[size_t(i)].movingToFixed, PoseModel::Rigid, progress);
  });
  progress.check();
  if (std::getenv("WSI_DEBUG_WHOLE"))
    for (size_t i = 0; i < cands.size(); ++i)
      std::fprintf(stderr, "candidate %zu %-8s angle %7.1f cost %.3f -> refined angle %7.1f score %.4f\n", i,
                   cands[i].path, rotationAngle(cands[i].movingToFixed) / kDeg, cands[i].cost,
                   rotationAngle(coarse[i].movingToFixed) / kDeg, coarse[i].score);
  size_t best = 0;
  for (size_t i = 1; i < coarse.size(); ++i)
    if (coarse[i].score > coarse[best].score) best = i;
  const TissueFrame frame = tissueFrame(moving);
  double rival = 0;
  for (size_t i = 0; i < coarse.size(); ++i)
    if (!samePose(coarse[i].movingToFixed, coarse[best].movingToFixed, frame)) rival = std::max(rival, coarse[i].score);

  ScoredPose pose = coarse[best];
  for (int l = coarsest - 1; l >= 0; --l) pose = scorer.refine(l, pose.movingToFixed, PoseModel::Rigid, progress);
  WholeTissueResult r;
  if (params.model == PoseModel::Affine) {  // from the rigid result, coarse to fine again
    ScoredPose affine = pose;
    for (int l = coarsest; l >= 0; --l) affine = scorer.refine(l, affine.movingToFixed, PoseModel::Affine, progress);
    if (affine.score >= pose.score && plausibleAffine(affine.movingToFixed)) {
      pose = affine;
      r.model = PoseModel::Affine;
    }
  }
  r.movingToFixed = pose.movingToFixed;
  r.angleDeg = rotationAngle(r.movingToFixed) / kDeg;
  r.ssd = cands[best].cost;
  r.path = cands[best].path;
  r.metric = toString(np.metric);
  r.score = pose.score;
  r.rivalScore = rival;
  r.topScore = coarse[best].score;
  r.candidates = int(cands.size());
  const double top = coarse[best].score;
  r.confidence = top > 0 ? std::clamp((top - rival) / top, 0.0, 1.0) : 0.0;
  return r;
}

WholeTissueResult selectByShape(const PreparedSlice& fixed, const PreparedSlice& moving,
                                const WholeTissueParams& params, Progress& progress) {
  const RotationSearch s = searchRotations(fixed.segmented, fixed.downsample, moving.segmented, moving.downsample,
                                           params.search, true, progress);
  if (s.candidates.empty()) return failed("no tissue overlap");
  WholeTissueResult r;
  r.movingToFixed = s.candidates.front().movingToFixed;
  r.angleDeg = rotationAngle(r.movingToFixed) / kDeg;
  r.ssd = s.candidates.front().cost;
  r.confidence = s.confidence;
  r.path = "shape";
  r.candidates = 1;
  return r;
}

bool hasTissue(const cv::Mat& m) { return !m.empty() && cv::countNonZero(m) > 0; }

}  // namespace

WholeTissueResult alignWholeTissue(const PreparedSlice& fixed, const PreparedSlice& moving,
                                   const WholeTissueParams& params, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const bool scored = params.selection == WholeTissueSelection::Scored;
  auto usable = [&](const PreparedSlice& s) {
    return s.status != StageStatus::Failed && (scored ? hasTissue(s.stainMask) : hasTissue(s.segmented));
  };
  if (!usable(fixed))
    return failed("fixed slice: " + (fixed.message.empty() ? std::string("no tissue") : fixed.message));
  if (!usable(moving))
    return failed("moving slice: " + (moving.message.empty() ? std::string("no tissue") : moving.message));
  WholeTissueResult r =
      scored ? selectByScore(fixed, moving, params, progress) : selectByShape(fixed, moving, params, progress);
  r.seconds = since(start);
  return r;
}

}  // namespace wsi
