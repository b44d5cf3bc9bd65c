#include "core/register/PoseMetric.h"

#include "core/register/MiMetric.h"
#include "core/register/NgfMetric.h"

namespace wsi {

std::unique_ptr<PoseMetric> makePoseMetric(PoseMetricKind kind, const cv::Mat& fixed, const cv::Mat& fixedMask,
                                           const cv::Mat& moving, const cv::Mat& movingMask, double sigma, double eta,
                                           int maxSamples) {
  if (kind == PoseMetricKind::Mi)
    return std::make_unique<MiMetric>(fixed, fixedMask, moving, movingMask, sigma, maxSamples);
  return std::make_unique<NgfMetric>(fixed, fixedMask, moving, movingMask, sigma, eta);
}

}  // namespace wsi
