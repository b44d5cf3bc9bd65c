#pragma once
// A generated stack's truth lumen seen in a registered ROI frame: how the benchmark and the tests
// score a segmentation against the generator (bench/BenchTool.cpp lumen-truth, tests/core/lumen).
#include <string>

#include "core/lumen/RoiFrame.h"
#include "core/metrics/GroundTruth.h"

namespace wsi {

// The truth lumen of vessel `id` in section k warped into `frame` the way segmentation sees the
// slides (frameRect, nearest neighbour). With `merged`, the union of every vessel's truth lumen
// restricted to the connected parts that touch vessel `id`'s (what the image shows when two lumens
// touch: one pale region). Empty when section k has no such vessel; IoError naming an unreadable mask.
cv::Mat truthLumen(const GroundTruth& truth, const RoiFrame& frame, size_t k, const std::string& id, bool merged);

}  // namespace wsi
