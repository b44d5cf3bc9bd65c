#pragma once
// Generators of whole-tissue pose candidates (moving level-0 px -> fixed level-0 px), scored and
// refined afterwards by a stain-invariant metric (PoseRefine.h): the full-circle rotation search with FFT translations
// (WholeTissueAlign.cpp) on segmented shapes or stain images, and SIFT matches with RANSAC on the
// stain images (WholeTissueFeatures.cpp), which needs neither an outline nor a similar stain.
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Progress.h"
#include "core/common/Transform.h"
#include "core/register/WholeTissue.h"

namespace wsi {

struct PoseCandidate {
  Transform movingToFixed = Transform::Identity();  // level 0
  double cost = 1;                                  // the generator's own cost (lower is better)
  const char* path = "";                            // which generator: "shape", "stain", "features"
};

struct RotationSearch {
  std::vector<PoseCandidate> candidates;  // best first, at least separationDeg apart
  double confidence = 0;                  // separation of the best angle from the best other one
};

// `fixed`, `moving`: CV_32F, 0 outside the tissue, `*Ds` level-0 px per px. `fineStage`: refine
// the best candidates again at refineMaxSide and return the best one only (the paper's search).
RotationSearch searchRotations(const cv::Mat& fixed, double fixedDs, const cv::Mat& moving, double movingDs,
                               const WholeTissueSearchParams& p, bool fineStage, Progress& progress);

// SIFT keypoints of a stain image inside `mask` (computed once per slice, in prepareImage).
SliceFeatures describeSlice(const cv::Mat& stainGrey, const cv::Mat& mask);

// SIFT on the 8-bit stain images inside the tissue, ratio test, RANSAC rigid fit. Empty when fewer
// than `minInliers` matches agree.
std::vector<PoseCandidate> featureCandidates(const PreparedSlice& fixed, const PreparedSlice& moving, int minInliers);

}  // namespace wsi
