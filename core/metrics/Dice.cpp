#include "core/metrics/Dice.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/Error.h"

namespace wsi {

double dice(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) throw UsageError("dice", "masks differ in size");
  const int na = cv::countNonZero(a), nb = cv::countNonZero(b);
  if (na + nb == 0) return std::numeric_limits<double>::quiet_NaN();
  // Non-zero = inside for any values: a bitwise a & b would count 1 and 2 as disjoint.
  const int both = cv::countNonZero((a != 0) & (b != 0));
  return 2.0 * both / double(na + nb);
}

MeanStd meanStd(const std::vector<double>& values) {
  MeanStd s;
  double sum = 0, sq = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, sq += v * v, ++s.count;
  if (s.count == 0) return {std::numeric_limits<double>::quiet_NaN(), 0, 0};
  s.mean = sum / s.count;
  s.std = std::sqrt(std::max(0.0, sq / s.count - s.mean * s.mean));
  return s;
}

double median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  double m = values[mid];
  if (values.size() % 2 == 0) m = (m + *std::max_element(values.begin(), values.begin() + mid)) / 2;
  return m;
}

}  // namespace wsi
