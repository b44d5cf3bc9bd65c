#pragma once
// Stages 1-2 of the pipeline: preprocessing, Mumford-Shah (or k-means) segmentation and the
// whole-tissue rigid search over any rotation and translation. Work happens on a low-resolution
// image of each slice (the "analysis image"); the result is returned in level-0 coordinates.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/common/Status.h"
#include "core/common/Transform.h"
#include "core/io/SlideSource.h"
#include "core/preprocess/TissuePreprocessor.h"
#include "core/segment/Segmenter.h"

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

struct WholeTissueParams {
  int analysisMaxSide = 1024;  // long side of the analysis image read from the pyramid
  PreprocessParams preprocess;
  SegmentParams segment;
  WholeTissueSearchParams search;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WholeTissueParams, analysisMaxSide, preprocess, segment, search)

// A slice made ready for whole-tissue work; computed once per slice and shared by both pairs.
struct PreparedSlice {
  double downsample = 1.0;  // level-0 px per analysis px
  cv::Size level0Size;
  cv::Mat cleanedRgb;                    // analysis image, outside the tissue hull set to white
  cv::Mat tissueMask;                    // CV_8U 0/255
  cv::Mat segmented;                     // CV_32F, piecewise-constant; 0 outside the tissue
  StageStatus status = StageStatus::Ok;  // Failed when no tissue was found
  std::string message;
  double seconds = 0;
};

struct WholeTissueResult {
  Transform movingToFixed = Transform::Identity();  // level-0 px of moving -> level-0 px of fixed
  double angleDeg = 0;
  double ssd = 0;         // normalised SSD at the optimum
  double confidence = 0;  // in [0,1]: separation of the optimum from the best other angle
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
