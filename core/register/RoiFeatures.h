#pragma once
// The image of one ROI at one level as the regional stage uses it: its stain image (for the
// features and the cost), where the tissue is, and its SIFT keypoints with descriptors extended by
// the spatial coordinates.
#include <vector>

#include <opencv2/core.hpp>

#include "core/register/RegionalParams.h"
#include "core/stain/StainSeparation.h"

namespace wsi {

struct RoiImage {
  cv::Mat grey;    // CV_8UC1: the stain image (RegionalParams::channel), glass white
  cv::Mat tissue;  // CV_8UC1 0/255: tissue by optical density
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_32F, 128 + 2 columns (spatial coordinates appended)
};

// The stain image of an RGB ROI (`basis`: the slide's stain vectors; params.channel) and its tissue
// (params.tissueMinOd), without features: what RoiCost needs.
RoiImage stainRoi(const cv::Mat& rgb, const RegionalParams& params, const StainBasis& basis = {});
// The same with its SIFT features (params: layers, thresholds, upsample, maxKeypoints, spatialWeight).
RoiImage describeRoi(const cv::Mat& rgb, const RegionalParams& params, const StainBasis& basis = {});

// Tissue in an RGB image by its mean optical density (above `minOd`), CV_8U 0/255.
cv::Mat roiTissue(const cv::Mat& rgb, double minOd);

}  // namespace wsi
