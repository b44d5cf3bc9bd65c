#pragma once
// Normalised gradient fields (Haber & Modersitzki, 2006; the measure of the ANHIR challenge's best
// methods) between a fixed image and a moving image under a transform:
//     s(T) = mean over the common mask of (∇F · ∇M∘T⁻¹)² / ((|∇F|² + εF²) (|∇M∘T⁻¹|² + εM²))
// It is in [0, 1]: 1 when every edge lines up, whatever its contrast or polarity — so a stain
// change, which changes contrasts but not where the edges are, changes it little; unrelated
// textures score about 0.2–0.3. ε = eta × the RMS gradient of the image over its mask, so flat
// noise counts for little. The score is scaled down when the common mask is smaller than half of
// the smaller mask (a transform that slides the tissue apart cannot win on a sliver of overlap).
// Images are CV_32F of any range (stain amounts), smoothed by a Gaussian of `sigma` px first.
#include <opencv2/core.hpp>

#include "core/common/Transform.h"
#include "core/register/PoseMetric.h"

namespace wsi {

class NgfMetric : public PoseMetric {
 public:
  NgfMetric(const cv::Mat& fixed, const cv::Mat& fixedMask, const cv::Mat& moving, const cv::Mat& movingMask,
            double sigma, double eta = 0.3);
  // `movingToFixed` maps moving px to fixed px. 0 when the images do not overlap.
  double score(const Transform& movingToFixed) const override;
  cv::Size fixedSize() const { return m_fixedMask.size(); }
  cv::Size movingSize() const { return m_movingMask.size(); }

 private:
  cv::Mat m_fgx, m_fgy, m_fden;  // fixed gradient and |∇F|² + εF²
  cv::Mat m_fixedMask;           // CV_8U
  cv::Mat m_moving, m_movingMask;
  double m_movingEps2 = 0;
  double m_fixedArea = 0, m_movingArea = 0;
};

// Gaussian smoothing then 3×3 Sobel derivatives scaled to px⁻¹ (CV_32F).
void smoothedGradient(const cv::Mat& image, double sigma, cv::Mat& gx, cv::Mat& gy);

}  // namespace wsi
