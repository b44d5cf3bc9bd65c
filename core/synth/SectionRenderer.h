#pragma once
// Renders any rectangle of a section (RGB) or of one vessel's lumen mask through one per-pixel
// mapping (warp, artefacts, inverse rigid motion), so images and masks agree exactly.
#include <opencv2/core.hpp>

#include "core/synth/SectionModel.h"

namespace wsi::synth {

// `rgb` becomes CV_8UC3 (R, G, B order) of rect.size(); parallel over 128 px tiles.
void renderSection(const SectionModel& model, const cv::Rect& rect, cv::Mat& rgb);
// CV_8U 0/255: pixels whose primary layer is inside the lumen of tube `tube` and not glass — the
// whole lumen, whatever it holds. `contentMask` (if given) receives the part of it the lumen's
// content (plasma, cells) covers.
cv::Mat renderLumenMask(const SectionModel& model, int tube, const cv::Rect& rect, cv::Mat* contentMask = nullptr);

}  // namespace wsi::synth
