#pragma once
// Registered lumen masks from a generated stack's ground truth (its masks/ folder), warped by a
// registration into the ROI frame: what the CLI exports when no segmentation is at hand.
#include <string>

#include "core/lumen/RegisteredMasks.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/RegistrationIo.h"

namespace wsi {

// The truth vessel nearest to ROI `roi` (or named like it), each section's mask warped by
// finalToRef[roi] into the ROI box at `downsample`. UsageError when the truth has another number
// of sections than the registration; IoError naming an unreadable mask.
RegisteredMasks registeredTruthMasks(const GroundTruth& truth, const StackTransforms& t, int roi, double downsample);

}  // namespace wsi
