#pragma once
// Stage 1 of the pipeline (paper, section Implementation): find the tissue on a low-resolution
// RGB "analysis image" and blank the debris and stain outside it.
//
//   grey -> Gaussian (sigmaPx) -> threshold at the image mean (tissue is darker than the white
//   background) -> closing then opening with a disk (diskRadiusPx) -> external contours ->
//   keep the primary contour and the other large ones -> white outside their convex hull.
//
// Contour rule: every external contour gets score = area / (1 + 4 d^2), d = distance of its
// centroid from the image centre divided by half the image diagonal (0 at the centre, 1 at a
// corner, where an equal area scores 1/5). The best-scoring contour is kept, and so is every other
// contour whose area exceeds keepAreaFraction of the image (the published code's 1/20 rule; set 0
// to keep only the primary contour). Contours smaller than minAreaFraction are never tissue.
//
// Pixel parameters are given for an analysis image whose long side is referenceSide px and are
// scaled linearly to the actual image. For speed the smoothing, threshold and morphology run on
// the grey image downscaled to workMaxSide (the result is smooth at that scale anyway); the mask
// is upsampled (linear, threshold at half) before the contours are taken at full size.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Status.h"

namespace wsi {

struct PreprocessParams {
  int referenceSide = 1024;        // long side (px) the pixel parameters below refer to
  double sigmaPx = 10.0;           // Gaussian smoothing before the threshold
  double diskRadiusPx = 20.0;      // closing/opening structuring element radius
  double keepAreaFraction = 0.05;  // also keep contours larger than this fraction of the image
  double minAreaFraction = 0.002;  // below this fraction of the image a contour is never tissue
  int workMaxSide = 512;           // the mask is computed at most at this long side (0: full size)
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PreprocessParams, referenceSide, sigmaPx, diskRadiusPx,
                                                keepAreaFraction, minAreaFraction, workMaxSide)

struct PreprocessResult {
  cv::Mat tissueMask;  // CV_8U 0/255: the kept contours, filled (holes such as lumina included)
  cv::Mat hullMask;    // CV_8U 0/255: convex hull of the kept contours
  cv::Mat cleanedRgb;  // input with everything outside the hull set to white
  int contoursKept = 0;
  StageStatus status = StageStatus::Ok;  // Failed when no tissue contour was found
  std::string message;
};

// `rgb` is CV_8UC3 in R,G,B order (or CV_8UC1 grey). Throws UsageError on an empty or
// unsupported image; no tissue is a Failed status, not an exception.
PreprocessResult preprocessTissue(const cv::Mat& rgb, const PreprocessParams& params);

// Morphological closing / opening of a 0/255 mask with a Euclidean disk of `radius` px, computed
// with distance transforms (linear time whatever the radius).
cv::Mat closeWithDisk(const cv::Mat& mask, double radius);
cv::Mat openWithDisk(const cv::Mat& mask, double radius);

}  // namespace wsi
