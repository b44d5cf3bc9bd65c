#pragma once
// The image of one ROI at one level as the regional stage uses it: its grey values (for the cost)
// and its SIFT keypoints with descriptors extended by the spatial coordinates.
#include <vector>

#include <opencv2/core.hpp>

#include "core/register/RegionalParams.h"

namespace wsi {

struct RoiImage {
  cv::Mat grey;                        // CV_8UC1
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;                 // CV_32F, 128 + 2 columns (spatial coordinates appended)
};

// Grey conversion of an RGB ROI image and its SIFT features (params: layers, thresholds, upsample,
// maxKeypoints, spatialWeight).
RoiImage describeRoi(const cv::Mat& rgb, const RegionalParams& params);

}  // namespace wsi
