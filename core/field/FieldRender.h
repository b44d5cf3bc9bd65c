#pragma once
// Resampling a section through its merged field (core/field/MergedField.h): the counterpart of
// renderWarped (core/register/WarpedRegion.h) for a deformation instead of a matrix.
#include <opencv2/core.hpp>

#include "core/field/MergedField.h"
#include "core/io/SlideSource.h"

namespace wsi {

// The part `refRect0` (reference level-0 px) of `slide` resampled through `field`, at `downsample`
// level-0 px per output px: RGB CV_8UC3 of size round(refRect0.size / downsample), white outside
// the slide. Reads only the source region the output maps onto, from the level suited to
// `downsample`. Equals renderWarped(slide, field.wholeToRef(), …) where the field has no pull.
cv::Mat renderThroughField(const SlideSource& slide, const SectionField& field, double downsample,
                           const cv::Rect2d& refRect0);

}  // namespace wsi
