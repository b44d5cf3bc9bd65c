#pragma once
// Stages 1-2 of the pipeline: preprocessing, Mumford-Shah (or k-means) segmentation and the
// whole-tissue search over any rotation and translation. Work happens on a low-resolution image of
// each slice (the "analysis image"); the result is returned in level-0 coordinates.
//
// Selection "scored" (default): pose candidates come from the paper's segmented-shape search, from
// the same search on the stain images (tissue that fills the frame has no outline to match), from
// SIFT matches on the stain images and identity; every candidate is scored by a stain-invariant
// similarity of the stain images (mutual information or normalised gradient fields, PoseMetric)
// and the best are refined coarse to fine (PoseRefine). Selection "shape": the paper's search alone.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/common/Status.h"
#include "core/common/Transform.h"
#include "core/io/SlideSource.h"
#include "core/preprocess/TissuePreprocessor.h"
#include "core/register/PoseRefine.h"
#include "core/segment/Segmenter.h"
#include "core/stain/StainSeparation.h"

namespace wsi {

struct WholeTissueSearchParams {
  double coarseAngleStepDeg = 6.0;  // full circle at this step on a coarse image
  int coarseMaxSide = 192;          // long side of the coarse search image
  double fineAngleStepDeg = 0.5;    // refinement around the best coarse angles
  int refineCandidates = 3;         // coarse minima refined (first on the coarse image)
  int fineCandidates = 1;           // of those, how many are refined again at refineMaxSide
  int refineMaxSide = 512;          // long side of the refinement image (0: the analysis image)
  double separationDeg = 20.0;      // candidates and the confidence's rival are this far apart
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WholeTissueSearchParams, coarseAngleStepDeg, coarseMaxSide,
                                                fineAngleStepDeg, refineCandidates, fineCandidates, refineMaxSide,
                                                separationDeg)

// scored: candidates scored and refined by refine.metric | shape: the paper's segmented-shape search
enum class WholeTissueSelection { Scored, Shape };
template <>
struct EnumNames<WholeTissueSelection> {
  static constexpr std::pair<WholeTissueSelection, std::string_view> names[] = {
      {WholeTissueSelection::Scored, "scored"}, {WholeTissueSelection::Shape, "shape"}};
};

struct WholeTissueParams {
  int analysisMaxSide = 1024;  // long side of the analysis image read from the pyramid
  PreprocessParams preprocess;
  SegmentParams segment;
  WholeTissueSearchParams search;
  StainParams stain;  // the stain image (channel) and its per-slide stain vectors
  WholeTissueSelection selection = WholeTissueSelection::Scored;
  PoseModel model = PoseModel::Affine;  // the map refined last (scored only; see WholeTissueSelect.cpp)
  bool stainSearch = true;              // the rotation search also on the stain images (scored only)
  bool textureSearch = true;            // … and on the edge-density images: tissue that fills the frame (scored only)
  int candidateMaxSide = 128;  // long side of the stain and texture searches (the shape search: search.coarseMaxSide)
  bool featureSearch = false;  // SIFT + RANSAC candidates on the stain images (scored only; ~0.3 s per slice)
  int featureMinInliers = 8;   // fewer agreeing matches give no feature candidate
  PoseRefineParams refine;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WholeTissueParams, analysisMaxSide, preprocess, segment, search, stain,
                                                selection, model, stainSearch, textureSearch, candidateMaxSide,
                                                featureSearch, featureMinInliers, refine)

// SIFT keypoints (analysis px) and descriptors of a slice's stain image, for the feature candidates.
struct SliceFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

// A slice made ready for whole-tissue work; computed once per slice and shared by both pairs.
struct PreparedSlice {
  double downsample = 1.0;  // level-0 px per analysis px
  cv::Size level0Size;
  cv::Mat cleanedRgb;                    // analysis image, outside the tissue hull set to white
  cv::Mat tissueMask;                    // CV_8U 0/255
  cv::Mat segmented;                     // CV_32F, piecewise-constant; 0 outside the tissue
  StainBasis stain;                      // the slide's stain vectors
  cv::Mat stainAmount;                   // CV_32F: amount of the registration channel (OD units)
  cv::Mat stainGrey;                     // CV_8U: the same as a grey image (glass white)
  cv::Mat stainMask;                     // CV_8U 0/255: tissue by optical density
  cv::Mat texture;                       // CV_32F: local edge density of the OD, zero-mean in the tissue, 0 outside
  double textureDownsample = 1.0;        // level-0 px per texture px
  SliceFeatures features;                // when featureSearch is on
  StageStatus status = StageStatus::Ok;  // Failed when no tissue was found
  std::string message;
  double seconds = 0;
};

struct WholeTissueResult {
  Transform movingToFixed = Transform::Identity();  // level-0 px of moving -> level-0 px of fixed
  double angleDeg = 0;
  double ssd = 0;                      // normalised SSD at the optimum
  double confidence = 0;               // in [0,1]: separation of the optimum from the best other pose
  std::string path;                    // the candidate chosen: "identity", "shape", "stain", "features"
  PoseModel model = PoseModel::Rigid;  // of the result: rigid also when an affine one was dropped
  std::string metric;                  // what scored it (refine.metric), empty for selection "shape"
  double score = 0;                    // the metric at the result, finest level
  double rivalScore = 0;               // best score of a clearly different pose, coarsest level
  double topScore = 0;                 // the result's score on the coarsest level (compare with rivalScore)
  int candidates = 0;                  // how many poses were scored
  StageStatus status = StageStatus::Ok;
  std::string message;
  double seconds = 0;
};

PreparedSlice prepareSlice(const SlideSource& slide, const WholeTissueParams& params, Progress& progress);
// The same from an image already in memory (tests, plain images); `downsample` = level-0 px per px.
PreparedSlice prepareImage(const cv::Mat& rgb, double downsample, cv::Size level0Size, const WholeTissueParams& params,
                           Progress& progress);

WholeTissueResult alignWholeTissue(const PreparedSlice& fixed, const PreparedSlice& moving,
                                   const WholeTissueParams& params, Progress& progress);

}  // namespace wsi
