// Feature candidates for the whole-tissue stage: SIFT on the stain images of both slices (inside
// the tissue), Lowe's ratio test, and a RANSAC fit of a 4-DoF similarity by OpenCV
// (estimateAffinePartial2D) whose scale is then dropped: the candidate is rigid, and the NGF
// refinement that follows decides the rest.
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include "core/register/WholeTissueCandidates.h"

namespace wsi {

SliceFeatures describeSlice(const cv::Mat& stainGrey, const cv::Mat& mask) {
  SliceFeatures f;
  if (stainGrey.empty()) return f;
  auto sift = cv::SIFT::create(2000, 3, 0.02, 10, 1.6);
  sift->detectAndCompute(stainGrey, mask, f.keypoints, f.descriptors);
  return f;
}

std::vector<PoseCandidate> featureCandidates(const PreparedSlice& fixed, const PreparedSlice& moving, int minInliers) {
  std::vector<PoseCandidate> out;
  const SliceFeatures &ff = fixed.features, &fm = moving.features;
  if (ff.descriptors.rows < minInliers || fm.descriptors.rows < minInliers) return out;
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(fm.descriptors, ff.descriptors, knn, 2);
  std::vector<cv::Point2f> from, to;  // level-0 px (pixel centres)
  const Transform sm = pixelScale(moving.downsample), sf = pixelScale(fixed.downsample);
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance >= 0.8f * m[1].distance) continue;
    const cv::Point2d a = apply(sm, cv::Point2d(fm.keypoints[size_t(m[0].queryIdx)].pt));
    const cv::Point2d b = apply(sf, cv::Point2d(ff.keypoints[size_t(m[0].trainIdx)].pt));
    from.emplace_back(float(a.x), float(a.y));
    to.emplace_back(float(b.x), float(b.y));
  }
  if (int(from.size()) < minInliers) return out;
  std::vector<uchar> inliers;
  const cv::Mat a = cv::estimateAffinePartial2D(from, to, inliers, cv::RANSAC, 3.0 * fixed.downsample, 5000, 0.995);
  if (a.empty() || cv::countNonZero(inliers) < minInliers) return out;
  const double angle = std::atan2(a.at<double>(1, 0), a.at<double>(0, 0));
  // The rigid part about the inliers' centroid: rotation kept, scale dropped, centroids matched.
  cv::Point2d cf(0, 0), ct(0, 0);
  int n = 0;
  for (size_t i = 0; i < from.size(); ++i)
    if (inliers[i]) cf += cv::Point2d(from[i]), ct += cv::Point2d(to[i]), ++n;
  cf /= n, ct /= n;
  PoseCandidate c;
  c.movingToFixed = rigidAbout(angle, cf.x, cf.y, ct.x - cf.x, ct.y - cf.y);
  c.cost = 1.0 / n;
  c.path = "features";
  out.push_back(c);
  return out;
}

}  // namespace wsi
