#include "core/lumen/TruthLumen.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/register/WarpedRegion.h"

namespace wsi {

cv::Mat truthLumen(const GroundTruth& truth, const RoiFrame& frame, size_t k, const std::string& id, bool merged) {
  const cv::Rect2d box = frameRect(frame);
  cv::Mat own, all;
  for (const auto& v : truth.sections.at(k).vessels) {
    const cv::Mat m = cv::imread(v.maskPath, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw IoError(v.maskPath, "cannot read the truth mask");
    const cv::Mat w = renderWarpedMask(m, v.maskOffset, frame.toRef.at(k), frame.downsample, box);
    all = all.empty() ? w.clone() : (all | w);
    if (v.id == id) own = w;
  }
  if (own.empty() || !merged) return own;
  cv::Mat labels;
  const int n = cv::connectedComponents(all, labels, 8, CV_32S);
  cv::Mat out = cv::Mat::zeros(own.size(), CV_8UC1);
  for (int l = 1; l < n; ++l) {
    const cv::Mat part = labels == l;
    if (cv::countNonZero(part & own) > 0) out |= part;
  }
  return out;
}

}  // namespace wsi
