#pragma once
// The cost that picks one of the rigid proposals inside an ROI (paper: SSD; here by default minus the
// mutual information of the stain images over the pixels that are tissue in both ROIs, or the
// z-scored difference over them, plus a small penalty on how far the proposal moves the ROI centre —
// see docs/architecture.md, the regional stage).
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Progress.h"
#include "core/common/Transform.h"
#include "core/register/PoseMetric.h"
#include "core/register/RegionalParams.h"
#include "core/register/RoiFeatures.h"

namespace wsi {

struct Selection {
  int index = -1;  // best proposal, -1 = identity (the incoming estimate) is best
  double cost = 0;
  double agreement = 0;  // fraction of proposals within 2 px of the chosen one at the ROI centre
  bool rejectedJump = false;
};

class RoiCost {
 public:
  // Grey 8-bit images of the same size: fixed ROI and moving ROI (warped by the incoming estimate);
  // tissue is grey below params.tissueThreshold.
  RoiCost(const cv::Mat& fixedGrey8, const cv::Mat& movingGrey8, const RegionalParams& params);
  // The same with the images' own tissue masks (RoiImage::tissue).
  RoiCost(const RoiImage& fixed, const RoiImage& moving, const RegionalParams& params);

  // Cost of warping the moving ROI by `t` (ROI-local px, moving -> fixed). +inf when the tissue
  // overlap is below 10 % of the ROI.
  double evaluate(const Transform& t) const;
  // The same without the distance penalty: how well the images agree under `t`.
  double imageCost(const Transform& t) const;
  // Best of identity and `proposals`, never worse than identity by this cost.
  Selection select(const std::vector<Transform>& proposals, Progress& progress) const;
  // How much worse the cost gets when `t` is nudged (4 shifts and 2 turns that move the ROI by 1.5 %
  // of its side), relative to the nudged costs: ≈ 0 on a flat cost (no structure to lock on,
  // or a pose that is not the optimum), larger on a sharp optimum. Without the distance penalty.
  double sharpness(const Transform& t) const;

 private:
  double centreShift(const Transform& t) const;                         // in px of the full-size ROI
  double cornerDistance(const Transform& a, const Transform& b) const;  // largest ROI-corner distance, px
  void init(const cv::Mat& fixedGrey8, const cv::Mat& movingGrey8, const cv::Mat& fixedTissue,
            const cv::Mat& movingTissue);
  Transform toCostPx(const Transform& roiPx) const;  // the same map in px of the resampled cost images
  double evaluateScaled(const Transform& t) const;
  double m_scale = 1.0;  // cost image px per ROI px (<= 1)
  cv::Size m_roiSize;
  cv::Mat m_fixed, m_moving;             // CV_8U, resampled to at most costMaxSide
  cv::Mat m_fixedTissue;                 // CV_8U
  std::unique_ptr<PoseMetric> m_metric;  // cost "mi" / "ngf"
  const RegionalParams& m_params;
};

}  // namespace wsi
