#pragma once
// Adapter between the stack facade and the fine MI registration: renders both ROIs in the reference
// frame (at level 0, or downsampled so that the longer side is at most FineParams::maxSidePx) and
// converts the ROI-local affine back to level 0.
#include <opencv2/core.hpp>

#include "core/io/SlideSource.h"
#include "core/register/FineMI.h"
#include "core/register/RegionalParams.h"
#include "core/stain/StainSeparation.h"

namespace wsi {

// What the stain gate (FineParams::stainGate) judges a fine result by: the regional stage's cost
// (RoiCost) on the two ROIs' stain images, each from its slide's stain vectors.
struct FineGate {
  const RegionalParams* regional = nullptr;  // null: no gate, whatever params.stainGate says
  StainBasis fixedStain, movingStain;
};

// Skipped when params.enabled is false. With the gate, a result that makes the stain cost worse
// (beyond FineParams::stainGateTolerance), or that it cannot judge, is a Fallback: the regional
// estimate is kept, and the pair is not flagged for it.
FineResult runFineStage(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& movingToRef, const cv::Rect& roi0, const FineParams& params,
                        Progress& progress, const FineGate& gate = {});

// The fine result's ROI-local affine as a level-0 reference-frame transform (apply after regional).
Transform fineToLevel0(const FineResult& fine, const cv::Rect& roi0);

}  // namespace wsi
