#pragma once
// What the alignment check shows: one frame = a rectangle of the reference level-0 frame (an ROI
// box, or the whole reference slide), the downsample it is rendered at, and every registered
// section's transform into it. Plain data, no Qt widgets; built from a StackRegistration.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"
#include "core/field/MergedField.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

struct CheckFrame {
  int roi = -1;  // index into StackRegistration::rois; -1 = the whole stack
  std::string roiName;
  cv::Rect2d rect0;                // reference level-0 px
  double downsample = 1;           // level-0 px per rendered px
  std::vector<std::string> files;  // per section, stack order
  std::vector<Transform> toRef;    // per section: level-0 slice -> reference level-0
  // The whole stack through the merged field: per section its field (null, or no pull: toRef).
  std::vector<std::shared_ptr<const SectionField>> fields;
  int generation = 0;  // distinguishes frames with the same content but new inputs

  int sections() const { return static_cast<int>(files.size()); }
  cv::Size imageSize() const;  // rendered size in px
  bool whole() const { return roi < 0; }
};

// The smallest power-of-two downsample (>= 1) at which `size0` fits in `maxSide` px.
double fitDownsample(cv::Size2d size0, int maxSide);
// The frame of ROI `roi` (finalToRef), rendered at `downsample` (<= 0: fit into 2048 px).
CheckFrame roiFrame(const StackRegistration& reg, int roi, double downsample = 0);
// The whole reference slide fitted into `maxSide`, with the whole-tissue transforms (wholeToRef) and,
// when `merged`, every section's merged field (core/field/MergedField.h, a grid of 2 rendered px).
CheckFrame wholeFrame(const StackRegistration& reg, int maxSide = 1500, bool merged = true);

}  // namespace wsi::ui
