#pragma once
// Adapter between the stack facade and the fine MI registration: renders both ROIs in the reference
// frame (at level 0, or downsampled so that the longer side is at most FineParams::maxSidePx) and
// converts the ROI-local affine back to level 0.
#include <opencv2/core.hpp>

#include "core/io/SlideSource.h"
#include "core/register/FineMI.h"

namespace wsi {

// Skipped when params.enabled is false.
FineResult runFineStage(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& movingToRef, const cv::Rect& roi0, const FineParams& params,
                        Progress& progress);

// The fine result's ROI-local affine as a level-0 reference-frame transform (apply after regional).
Transform fineToLevel0(const FineResult& fine, const cv::Rect& roi0);

}  // namespace wsi
