#include "core/register/RoiFeatures.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace wsi {

RoiImage describeRoi(const cv::Mat& rgb, const RegionalParams& p) {
  RoiImage f;
  cv::cvtColor(rgb, f.grey, cv::COLOR_RGB2GRAY);
  auto sift = cv::SIFT::create(p.maxKeypoints, p.siftOctaveLayers, p.siftContrastThreshold, p.siftEdgeThreshold,
                               p.siftSigma);
  cv::Mat desc;
  if (p.siftUpsample) {
    sift->detectAndCompute(f.grey, cv::noArray(), f.keypoints, desc);
  } else {
    cv::Mat half;
    cv::resize(f.grey, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    sift->detectAndCompute(half, cv::noArray(), f.keypoints, desc);
    for (auto& k : f.keypoints) k.pt = k.pt * 2.f + cv::Point2f(0.5f, 0.5f), k.size *= 2.f;
  }
  if (desc.empty()) return f;
  f.descriptors.create(desc.rows, desc.cols + 2, CV_32F);
  desc.copyTo(f.descriptors.colRange(0, desc.cols));
  for (int i = 0; i < desc.rows; ++i) {
    f.descriptors.at<float>(i, desc.cols) = float(p.spatialWeight * f.keypoints[i].pt.x);
    f.descriptors.at<float>(i, desc.cols + 1) = float(p.spatialWeight * f.keypoints[i].pt.y);
  }
  return f;
}

}  // namespace wsi
