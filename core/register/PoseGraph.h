#pragma once
// Stack-level consistency of one ROI (issue 17, item 1). Every registered pair — consecutive, and
// the skip pairs i → i±2 — is an edge that says where one slice lies relative to another; the
// placements of all slices in the reference frame are then solved jointly by robust least squares,
// so that one bad pair is outvoted by the skip pairs around it instead of breaking the chain, and
// small errors no longer add up along it. The same idea as TrakEM2's cross-section alignment and
// OpenCV's stitching bundle adjuster; here each iteration is one linear solve, because a similarity
// (or an affine map) is linear in its parameters. With PoseModel::Rigid the result is made rigid
// about the ROI's centre; with PoseModel::Affine (the fine stage's placements) it stays affine.
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"
#include "core/register/PoseModel.h"

namespace wsi {

struct PoseEdge {
  int fixed = 0, moving = 0;
  Transform movingToFixed = Transform::Identity();  // level-0 px of `moving` -> level-0 px of `fixed`
  double weight = 1;
};

struct PoseGraphResult {
  std::vector<Transform> toRef;      // per slice, rigid (or affine), level-0 px -> the reference frame
  std::vector<double> edgeResidual;  // per edge: RMS disagreement at the ROI's points, reference px
  std::vector<double> edgeWeight;    // the robust weight each edge ended with (0..weight)
};

// `initial`: each slice's placement (the chain's); the reference slice keeps its own. `points`:
// reference-frame points where the edges are compared (the ROI's corners and centre). `scalePx`:
// the residual at which an edge's weight halves (Cauchy). Slices that no edge touches keep their
// initial placement; so does everything when there is no edge.
PoseGraphResult solvePoseGraph(const std::vector<Transform>& initial, int reference, const std::vector<PoseEdge>& edges,
                               const std::vector<cv::Point2d>& points, double scalePx, int iterations = 10,
                               PoseModel model = PoseModel::Rigid);

}  // namespace wsi
