#pragma once
// A registered slice is a lazy view: the source slide plus its transform into the reference frame.
// Pixels are warped only for the region asked for.
#include <opencv2/core.hpp>

#include "core/common/Transform.h"
#include "core/io/SlideSource.h"

namespace wsi {

// The part `refRect0` (level-0 px of the reference frame) of `slide` warped by `toRef` (slide
// level-0 -> reference level-0), sampled at `downsample` level-0 px per output px. RGB CV_8UC3 of
// size round(refRect0.size / downsample); outside the slide is white. Reads only the source region
// that maps into refRect0, from the pyramid level suited to `downsample`.
cv::Mat renderWarped(const SlideSource& slide, const Transform& toRef, double downsample, const cv::Rect2d& refRect0);

// The same for a single-channel mask image placed at `offset0` (level-0 px) in the slide, nearest
// neighbour; outside the mask is 0.
cv::Mat renderWarpedMask(const cv::Mat& mask, cv::Point offset0, const Transform& toRef, double downsample,
                         const cv::Rect2d& refRect0);

// Luminance (Rec. 601) of an RGB image as CV_32F.
cv::Mat luminance(const cv::Mat& rgb);

}  // namespace wsi
