#pragma once
// Tissue found by its optical density, for slides the paper's preprocessing (threshold at the mean
// luminance, core/preprocess) does not suit: tissue that fills the frame (no glass, so the mean
// splits the tissue itself), sparse cytology, a grey scanner background.
//
//   mean OD, Gaussian (smoothPx) -> threshold t -> closing (closeRadiusPx) -> components above
//   minAreaFraction of the image.
// t is Otsu's threshold of the smoothed OD, kept within [g + minContrast, g + maxContrast] where g
// is the glass level (the 2nd percentile of the smoothed OD): on a slide with glass Otsu separates
// glass and tissue; on one filled by tissue Otsu would split the tissue and the cap keeps its
// pale parts; on a grey background the floor follows the background.
#include <opencv2/core.hpp>

namespace wsi {

struct DensityTissueParams {
  double smoothPx = 3.0;
  double closeRadiusPx = 6.0;
  double minContrast = 0.015;  // OD above the glass level
  double maxContrast = 0.04;
  double minAreaFraction = 0.001;
};

// `meanOd` CV_32F (meanOpticalDensity). Pixel parameters are for an image of 1024 px long side and
// scale with the actual one. Returns CV_8U 0/255 (all 0 when nothing stands out from the glass).
cv::Mat densityTissueMask(const cv::Mat& meanOd, const DensityTissueParams& p = {});

}  // namespace wsi
