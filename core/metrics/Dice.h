#pragma once
// The similarity index of the paper: Dice = 2|A∩B| / (|A| + |B|) of two binary masks.
#include <vector>

#include <opencv2/core.hpp>

namespace wsi {

// Masks of the same size, non-zero = inside. NaN when both are empty (undefined, not perfect).
double dice(const cv::Mat& a, const cv::Mat& b);

struct MeanStd {
  double mean = 0, std = 0;
  int count = 0;
};
// Mean and (population) standard deviation of the finite values.
MeanStd meanStd(const std::vector<double>& values);
double median(std::vector<double> values);

}  // namespace wsi
