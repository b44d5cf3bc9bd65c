#include "core/vessel/CentrelineGeometry.h"

#include <algorithm>
#include <cmath>

namespace wsi {

double polylineLength(const Polyline3& p) {
  double len = 0;
  for (size_t k = 1; k < p.size(); ++k) len += (p[k] - p[k - 1]).norm();
  return len;
}

Polyline3 resampleByLength(const Polyline3& p, double step) {
  if (p.size() < 2) return p;
  const double total = polylineLength(p);
  const int n = std::max(1, int(std::lround(total / step)));
  Polyline3 out;
  out.reserve(size_t(n) + 1);
  size_t seg = 0;
  double segStart = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = total * k / n;
    while (seg + 2 < p.size() && segStart + (p[seg + 1] - p[seg]).norm() < s)
      segStart += (p[seg + 1] - p[seg]).norm(), ++seg;
    const double len = (p[seg + 1] - p[seg]).norm();
    const double t = len > 0 ? std::clamp((s - segStart) / len, 0.0, 1.0) : 0.0;
    out.push_back(p[seg] + t * (p[seg + 1] - p[seg]));
  }
  out.front() = p.front(), out.back() = p.back();
  return out;
}

Polyline3 smoothKeepingEnds(const Polyline3& p, double step, double sigma) {
  const int n = int(p.size());
  if (n < 3 || !(sigma > 0)) return p;
  const int half = std::max(1, int(std::ceil(3 * sigma / step)));
  std::vector<double> w(size_t(half) + 1);
  for (int k = 0; k <= half; ++k) w[size_t(k)] = std::exp(-0.5 * std::pow(k * step / sigma, 2));
  // Odd reflection about an end e: p(e - k) = 2 p(e) - p(e + k); beyond twice the length, clamped.
  const auto at = [&](int i) -> Eigen::Vector3d {
    if (i < 0) return 2 * p.front() - p[size_t(std::min(-i, n - 1))];
    if (i >= n) return 2 * p.back() - p[size_t(std::max(2 * (n - 1) - i, 0))];
    return p[size_t(i)];
  };
  Polyline3 out(p.size());
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d sum = w[0] * p[size_t(i)];
    double ws = w[0];
    for (int k = 1; k <= half; ++k) sum += w[size_t(k)] * (at(i - k) + at(i + k)), ws += 2 * w[size_t(k)];
    out[size_t(i)] = sum / ws;
  }
  out.front() = p.front(), out.back() = p.back();
  return out;
}

}  // namespace wsi
