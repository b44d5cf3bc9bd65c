#pragma once
// elastix/transformix TransformParameters files for our transforms. elastix's transform maps a point
// of the FIXED image (here: the reference frame, the output grid) to the MOVING image (the slice),
// in physical coordinates: the inverse of our slice -> reference matrix, scaled by each image's
// physical unit. Pixel i of an image at downsample d has the physical coordinate i·d·unit (origin
// 0), so a moving image given to transformix needs spacing d·unit (an MHD's ElementSpacing).
#include <string>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"

namespace wsi {

struct ElastixGrid {
  cv::Rect2d rect0;              // output region, reference level-0 px
  double downsample = 1;         // level-0 px per output px
  cv::Point2d unitRef{1, 1};     // physical units per level-0 px of the reference (x, y)
  cv::Point2d unitMoving{1, 1};  // the same for the slice
  int defaultPixel = 255;        // outside the moving image (white, like our renders)
};

// The text of an AffineTransform TransformParameters file (6 parameters, centre of rotation at the
// centre of the output grid) that makes transformix resample the slice like renderWarped.
std::string elastixParameters(const Transform& sliceToRef, const ElastixGrid& grid);

// The same for a deformation: a DeformationFieldTransform reading the displacement image `fieldMhd`
// (core/export/FieldExport: fixed physical point -> its displacement to the moving physical point).
std::string elastixFieldParameters(const std::string& fieldMhd, const ElastixGrid& grid);

}  // namespace wsi
