#include "core/register/RoiFeatures.h"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace wsi {

cv::Mat roiTissue(const cv::Mat& rgb, double minOd) {
  cv::Mat od = meanOpticalDensity(rgb);
  cv::GaussianBlur(od, od, cv::Size(), 1.5);
  return od > minOd;
}

RoiImage stainRoi(const cv::Mat& rgb, const RegionalParams& p, const StainBasis& basis) {
  RoiImage f;
  f.grey = stainImage(rgb, p.channel, basis);
  f.tissue = roiTissue(rgb, p.tissueMinOd);
  return f;
}

RoiImage describeRoi(const cv::Mat& rgb, const RegionalParams& p, const StainBasis& basis) {
  RoiImage f = stainRoi(rgb, p, basis);
  auto sift =
      cv::SIFT::create(p.maxKeypoints, p.siftOctaveLayers, p.siftContrastThreshold, p.siftEdgeThreshold, p.siftSigma);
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
