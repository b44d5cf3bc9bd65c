#pragma once
// The lumen masks of one ROI through the registered stack: what segmentation and import produce,
// what the GUI edits, what Dice, the 3D mesh and the exports consume. All masks live in the
// registered ROI frame (the ROI box of the reference slice's level-0 frame) sampled at
// `downsample` level-0 px per mask px, so mask k of every section has the same size.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wsi {

struct RegisteredMasks {
  std::string roiName;
  cv::Rect box0;              // the ROI in reference level-0 px
  double downsample = 1;      // level-0 px per mask px
  double mppX = 0, mppY = 0;  // µm per level-0 px of the reference slice (0 = unknown)
  // One per registered slice, in stack order (active slices); CV_8UC1, 255 inside, 0 outside; an
  // empty Mat means "no mask for this section" (not the same as an empty lumen).
  std::vector<cv::Mat> sections;

  cv::Size maskSize() const {
    // The rounding of core/register/WarpedRegion.h (std::lround, at least 1 px).
    return {std::max(1, int(std::lround(box0.width / downsample))),
            std::max(1, int(std::lround(box0.height / downsample)))};
  }
};

}  // namespace wsi
