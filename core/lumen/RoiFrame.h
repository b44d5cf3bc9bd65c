#pragma once
// The registered ROI frame of one ROI through a finished registration: what import and
// segmentation need to put per-section pixels into RegisteredMasks (see RegisteredMasks.h).
#include <string>
#include <vector>

#include "core/common/Transform.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/register/RegistrationIo.h"
#include "core/register/StackRegistrar.h"

namespace wsi {

struct RoiFrame {
  RoiSpec roi;  // box in reference level-0 px
  int reference = 0;
  std::vector<std::string> files;  // slices in stack order
  std::vector<Transform> toRef;    // [slice] slice level-0 -> reference level-0 (final transforms)
  std::vector<cv::Size> sizes0;    // [slice] level-0 size (0x0 = unknown, e.g. unreadable)
  double downsample = 1;           // level-0 px per mask px
  double mppX = 0, mppY = 0;       // of the reference slice (0 = unknown)
};

// Largest side of the masks when the downsample is chosen automatically (`downsample` <= 0).
constexpr int kAutoMaskSide = 512;

// The frame of ROI `roi` (index or name, see findRoi) of a registration. `downsample` <= 0 picks the
// smallest power of two that keeps the ROI's longer side <= kAutoMaskSide mask px. Opens the slides
// for their level-0 sizes and the reference's mpp: IoError naming an unreadable reference slide;
// UsageError when the ROI box is not inside the reference slide.
RoiFrame roiFrame(const StackTransforms& t, int roi, double downsample);
// A registration run in memory: its level-0 sizes are known, the slides are opened only for the mpp.
RoiFrame roiFrame(const StackRegistration& reg, int roi, double downsample);

// The ROI index of `nameOrIndex` ("v1", or "0"/"1"… as 0-based index); UsageError listing the ROIs.
int findRoi(const std::vector<RoiSpec>& rois, const std::string& nameOrIndex);

// The mask size (RegisteredMasks::maskSize, cvRound of box / downsample) and the reference level-0
// rectangle to render so that renderWarped/renderWarpedMask (which round with lround) produce exactly
// that size: the ROI box's origin, maskSize × downsample (pixel centres as for the box itself).
cv::Size frameSize(const RoiFrame& frame);
cv::Rect2d frameRect(const RoiFrame& frame);

// RegisteredMasks with the frame's name, box, downsample and mpp, one empty Mat per section.
// UsageError for an inconsistent frame (transform count, reference, box or downsample).
RegisteredMasks emptyMasks(const RoiFrame& frame);

}  // namespace wsi
