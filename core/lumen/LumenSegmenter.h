#pragma once
// Semi-automatic lumen segmentation in the registered ROI. The lumen is the region enclosed by the
// vessel wall — glass, plasma, red cells and debris included — around a seed (default: the ROI
// centre). Per section:
//  1. a tissue score (core/lumen/LumenShape.h): local mean optical density + local texture; the
//     wall and the tissue are high, the lumen's glass and plasma low;
//  2. for a sweep of thresholds t, the region {score < t}, narrow channels through the wall cut by
//     an opening, and of its components (each with its own holes filled: what a pale rim encloses
//     — plasma, red cells — is lumen) the one overlapping the neighbour's lumen, else the innermost
//     one enclosing the seed, else the nearest (core/lumen/LumenRegion.h);
//  3. the candidate whose outline lies on the strongest score edge (the wall), weighed by its
//     solidity, wins; with a neighbour's lumen as prior, candidates whose area is within its
//     plausible range come first;
//  4. its outline is snapped to the fine-scale edge (the score's smoothing displaces it), notches
//     closed and the outline smoothed.
// The reference section is segmented first, the others outwards along the stack, each seeded deep
// inside its neighbour's lumen. Afterwards every section is checked (core/lumen/LumenReport.h): a
// mask on the ROI border, ragged, or with an area far from its neighbours' is flagged.
#include <optional>
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/lumen/LumenReport.h"
#include "core/lumen/RoiFrame.h"

namespace wsi {

struct LumenParams {
  double scoreSigmaPx = 2.0;             // Gaussian window (mask px) of the tissue score
  double textureWeight = 1.0;            // score = local mean OD + weight × local texture of OD
  int thresholdSteps = 64;               // thresholds tried between the score's 0.5th and 99.5th percentile
  int wallGapPx = 2;                     // opening radius: channels narrower than 2r+1 px through the wall are cut
  double minContrast = 0.05;             // a lumen's surroundings score at least this much (OD) above it
  int edgeReachPx = 3;                   // the outline may move this far to the fine-scale edge (0 = not)
  int closeRadiusPx = 5;                 // final closing: notches up to ~2r px wide (a red cell against the wall)
  int smoothRadiusPx = 2;                // final opening radius in mask px (0 = none)
  double minAreaFraction = 0.001;        // regions below this fraction of the ROI are noise
  double maxAreaFraction = 0.5;          // above: the region leaked into the background, never chosen
  double maxSeedDistanceFraction = 0.2;  // a region not at the seed must lie this close (× ROI side)
  double minOverlap = 0.1;               // IoU with the neighbour's lumen to follow it (else: seed)
  double maxAreaRatio = 2.0;             // flag (and prior range): area outside [1/r, r] × the neighbours'
  double maxBorderFraction = 0.15;       // flag: this much of the outline on the ROI border
  double minSolidity = 0.7;              // flag: area / convex hull area below this
  double maxContrastDrop = 3.0;          // a weak wall: contrast below 1/this × the neighbours'…
  double weakWallAreaRatio = 1.15;       // …flagged with an area outside [1/r, r] × the neighbours'
  std::vector<std::string> validate() const;
  FlagLimits flagLimits() const {
    return {maxAreaRatio, maxBorderFraction, minSolidity, maxContrastDrop, weakWallAreaRatio};
  }
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(LumenParams, scoreSigmaPx, textureWeight, thresholdSteps, wallGapPx,
                                                minContrast, edgeReachPx, closeRadiusPx, smoothRadiusPx,
                                                minAreaFraction, maxAreaFraction, maxSeedDistanceFraction, minOverlap,
                                                maxAreaRatio, maxBorderFraction, minSolidity, maxContrastDrop,
                                                weakWallAreaRatio)

struct SectionLumen {
  cv::Mat mask;  // CV_8UC1 255/0, empty when nothing was found
  LumenSectionReport report;
};

// One section: `rgb` is the registered ROI (RGB CV_8UC3), `seed` in its pixels, `previous` the
// neighbour's lumen (same size, may be empty) used as prior. The report's shape flags are set;
// the neighbour comparison is segmentLumen's.
SectionLumen segmentSection(const cv::Mat& rgb, cv::Point2d seed, const cv::Mat& previous, const LumenParams& params);

// The lumen of every section of an ROI, and what the segmentation says of each.
struct LumenStack {
  RegisteredMasks masks;
  std::vector<LumenSectionReport> reports;  // one per section
};

// The whole stack in `frame`. `seed0` in reference level-0 px (default: the ROI centre); UsageError
// when it lies outside the ROI. Unreadable slices get an empty Mat.
LumenStack segmentLumen(const RoiFrame& frame, const LumenParams& params, Progress& progress,
                        std::optional<cv::Point2d> seed0 = std::nullopt);

}  // namespace wsi
