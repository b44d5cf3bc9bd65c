#include "core/register/PoseMetric.h"

#include "core/common/Error.h"
#include "core/register/MiMetric.h"
#include "core/register/NgfMetric.h"

namespace wsi {

std::unique_ptr<PoseMetric> makePoseMetric(const std::string& kind, const cv::Mat& fixed, const cv::Mat& fixedMask,
                                           const cv::Mat& moving, const cv::Mat& movingMask, double sigma,
                                           double eta, int maxSamples) {
  if (kind == "mi") return std::make_unique<MiMetric>(fixed, fixedMask, moving, movingMask, sigma, maxSamples);
  if (kind == "ngf") return std::make_unique<NgfMetric>(fixed, fixedMask, moving, movingMask, sigma, eta);
  throw UsageError("metric", "unknown pose metric \"" + kind + "\" (mi, ngf)");
}

}  // namespace wsi
