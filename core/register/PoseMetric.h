#pragma once
// A similarity of a fixed image and a moving image under a pose (moving px -> fixed px), higher is
// better: what the whole-tissue stage scores its candidates with and refines them by.
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/common/EnumNames.h"
#include "core/common/Transform.h"

namespace wsi {

class PoseMetric {
 public:
  virtual ~PoseMetric() = default;
  virtual double score(const Transform& movingToFixed) const = 0;
};

// mi: mutual information (MiMetric) | ngf: normalised gradient fields (NgfMetric).
enum class PoseMetricKind { Mi, Ngf };
template <>
struct EnumNames<PoseMetricKind> {
  static constexpr std::pair<PoseMetricKind, std::string_view> names[] = {{PoseMetricKind::Mi, "mi"},
                                                                          {PoseMetricKind::Ngf, "ngf"}};
};

// Images CV_32F
// (stain amounts), masks CV_8U; `sigma` smooths before the gradients (ngf) or the histogram (mi);
// `maxSamples` > 0 lets mi visit a regular grid of at most that many fixed tissue pixels.
std::unique_ptr<PoseMetric> makePoseMetric(PoseMetricKind kind, const cv::Mat& fixed, const cv::Mat& fixedMask,
                                           const cv::Mat& moving, const cv::Mat& movingMask, double sigma, double eta,
                                           int maxSamples = 0);

}  // namespace wsi
