#pragma once
// The whole-tissue stage's selection and refinement by a stain-invariant similarity (PoseMetric:
// mutual information or normalised gradient fields) on a small pyramid of each slice's stain image:
// candidates from the searches are scored and refined coarse to fine, rigid (rotation +
// translation) or affine, by the downhill simplex of OpenCV (cv::DownhillSolver, Nelder–Mead) on
// parameters scaled so that one unit moves the tissue by about 1 px.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/common/Transform.h"
#include "core/register/PoseMetric.h"
#include "core/register/PoseModel.h"

namespace wsi {

struct PoseRefineParams {
  PoseMetricKind metric = PoseMetricKind::Mi;  // mutual information | normalised gradient fields
  int maxSide = 512;                           // long side of the finest pyramid level (px)
  int levels = 3;                              // pyramid levels, each half the previous (512, 256, 128)
  double sigmaPx = 1.0;              // Gaussian before the gradients (ngf) or the histogram (mi), px of every level
  double eta = 0.3;                  // ngf: ε = eta × the RMS gradient
  int maxIterations = 120;           // simplex iterations per level
  int samples = 30000;               // mi: a regular grid of at most this many tissue px per level is scored (0 = all)
  int candidates = 3;                // best candidates (by the coarsest level's score) refined to the finest
  double maskMarginFraction = 0.03;  // the tissue mask grown by this × the long side (the outline counts)
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PoseRefineParams, metric, maxSide, levels, sigmaPx, eta, maxIterations,
                                                samples, candidates, maskMarginFraction)

// One slice's stain image (amount, CV_32F) and tissue mask (CV_8U) at a few scales, finest first.
struct PosePyramid {
  std::vector<cv::Mat> image, mask;
  std::vector<double> downsample;  // level-0 px per px of each level
};
// From the analysis image (`downsample` level-0 px per px).
PosePyramid makePosePyramid(const cv::Mat& amount, const cv::Mat& mask, double downsample, const PoseRefineParams& p);

struct ScoredPose {
  Transform movingToFixed = Transform::Identity();  // level 0
  double score = 0;                                 // NGF at the level it was last scored on
};

// NGF of a pair of pyramids at each level, built once per pair.
class PosePairScorer {
 public:
  PosePairScorer(const PosePyramid& fixed, const PosePyramid& moving, const PoseRefineParams& p);
  int levels() const { return int(m_metrics.size()); }
  double score(int level, const Transform& movingToFixed0) const;
  // Refines a level-0 pose on `level` (fixed image centre as the pivot).
  ScoredPose refine(int level, const Transform& movingToFixed0, PoseModel model, Progress& progress) const;

 private:
  Transform toLevel(int level, const Transform& t0) const;
  Transform toLevel0(int level, const Transform& t) const;
  const PosePyramid& m_fixed;
  const PosePyramid& m_moving;
  const PoseRefineParams& m_params;
  std::vector<std::unique_ptr<PoseMetric>> m_metrics;
};

}  // namespace wsi
