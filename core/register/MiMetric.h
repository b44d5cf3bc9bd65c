#pragma once
// Mutual information of a fixed and a moving image under a pose, over the pixels that are tissue in
// both (the measure elastix's affine registration of stain pairs uses; it needs no relation between
// the two stains' intensities, only that one predicts the other):
//     MI = Σ p(a,b) log(p(a,b) / (p(a) p(b)))  over a joint histogram of `bins` × `bins`.
// Each image's values are mapped to bins between its 1st and 99th percentile over its mask; the
// moving value is split linearly between its two nearest bins (partial-volume style), which makes
// MI continuous in the pose. As with NgfMetric, the score is scaled down when the common mask is
// smaller than half of the smaller mask. With `maxSamples` > 0 only a regular grid of at most that
// many fixed tissue pixels is visited (0: all). Hand-written: OpenCV has no MI, ITK is not a dependency.
#include <vector>

#include <opencv2/core.hpp>

#include "core/register/PoseMetric.h"

namespace wsi {

class MiMetric : public PoseMetric {
 public:
  MiMetric(const cv::Mat& fixed, const cv::Mat& fixedMask, const cv::Mat& moving, const cv::Mat& movingMask,
           double sigma, int maxSamples = 0, int bins = 32);
  double score(const Transform& movingToFixed) const override;

 private:
  struct Sample {
    float x, y;  // a fixed pixel inside the fixed mask
    uchar bin;   // its bin
  };
  int m_bins;
  std::vector<Sample> m_samples;
  cv::Mat m_moving;      // CV_32F in bin units [0, bins − 1], with a border of one px of zeros
  cv::Mat m_movingMask;  // CV_8U, the same border
  double m_fixedArea = 0, m_movingArea = 0;
};

}  // namespace wsi
