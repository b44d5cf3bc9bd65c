#pragma once
// Small image helpers of the lumen segmentation (core/lumen/LumenSegmenter.h): the tissue score
// that separates a lumen (glass, plasma, red cells: smooth) from the vessel wall and the tissue
// around it (stained, textured), mask morphology and the shape measures that flag a leak.
#include <opencv2/core.hpp>

namespace wsi {

// Total optical density, Σ over R, G, B of −log10((I + 1) / 256) (3 × core/stain's mean optical
// density): 0 on white glass, higher the more stain absorbs. RGB CV_8UC3 in, CV_32FC1 out.
cv::Mat totalOpticalDensity(const cv::Mat& rgb);

// Tissue score: the local mean of the optical density plus `textureWeight` × its local texture
// (mean absolute difference from the 5×5 median), both in a Gaussian window of σ = `sigmaPx`. Glass
// and plasma are low; the stained wall (high density) and tissue (texture) are high. CV_32FC1.
cv::Mat tissueScore(const cv::Mat& rgb, double sigmaPx, double textureWeight);

// Gradient magnitude (3×3 Sobel) of a CV_32FC1 image.
cv::Mat gradientMagnitude(const cv::Mat& image);

// The outline of `mask` moved to the fine-scale edge: within `reach` px of it (inside and out),
// a pixel is lumen when its optical density (`od`, lightly smoothed) is below the midpoint between
// the mask's median and the median of a ring just outside; deeper inside the mask stays as it is.
// Undoes the displacement of the outline by the score's smoothing.
cv::Mat snapToEdge(const cv::Mat& od, const cv::Mat& mask, int reach);

cv::Mat disk(int radius);
// The parts of `mask` (4-connected) that touch `core`.
cv::Mat connectedTo(const cv::Mat& mask, const cv::Mat& core);
// `mask` (CV_8UC1, non-zero inside) with every region not connected to the image border filled.
cv::Mat fillHoles(const cv::Mat& mask);
// A point deep inside `mask` (the maximum of its distance transform); (-1, -1) for an empty mask.
cv::Point interiorPoint(const cv::Mat& mask);

struct MaskShape {
  double area = 0;            // px
  double solidity = 0;        // area / convex hull area of the largest outline
  double borderFraction = 0;  // share of the outline's pixels on the image border
  double edgeStrength = 0;    // mean of `gradient` along the outline (0 without a gradient image)
};
// Measures of the largest outer outline of `mask`; all zero for an empty mask.
MaskShape measureMask(const cv::Mat& mask, const cv::Mat& gradient = cv::Mat());

// Whether an area ratio lies within [1/limit, limit] (limit >= 1): the same lumen, size-wise.
inline bool withinAreaRatio(double ratio, double limit) { return ratio <= limit && ratio >= 1 / limit; }

}  // namespace wsi
