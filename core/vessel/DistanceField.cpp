#include "core/vessel/DistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

namespace wsi {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Squared distance transform of one line: d[q] = min_p (step²·(q − p)² + f[p]) over the sampled
// function f (0 at a feature, ∞ elsewhere, or the previous pass's squared distances).
void envelope1d(const double* f, int n, double step2, double* d, int* v, double* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    while (k >= 0) {
      const int p = v[k];
      const double s = ((f[q] + step2 * q * q) - (f[p] + step2 * p * p)) / (2 * step2 * (q - p));
      if (s > z[k]) {
        ++k, v[k] = q, z[k] = s;
        break;
      }
      --k;
    }
    if (k < 0) k = 0, v[0] = q, z[0] = -kInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  z[k + 1] = kInf;
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    d[q] = step2 * double(q - v[j]) * double(q - v[j]) + f[v[j]];
  }
}

// One pass along the axis with `stride` and `count` samples, over all lines of the grid.
void pass(std::vector<double>& field, const VoxelGrid& g, int axis) {
  const int n = axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz;
  const size_t stride = axis == 0 ? 1 : axis == 1 ? size_t(g.nx) : size_t(g.nx) * size_t(g.ny);
  const double step = axis == 0 ? g.sx : axis == 1 ? g.sy : g.sz;
  const int lines = int(field.size() / size_t(n));
  cv::parallel_for_(cv::Range(0, lines), [&](const cv::Range& r) {
    const size_t len = static_cast<size_t>(n);
    std::vector<double> f(len), d(len), z(len + 1);
    std::vector<int> v(len);
    for (int line = r.start; line < r.end; ++line) {
      // The line's first element: lines enumerate the other two axes.
      size_t base;
      if (axis == 0) base = size_t(line) * size_t(g.nx);
      else if (axis == 1) base = size_t(line / g.nx) * size_t(g.nx) * size_t(g.ny) + size_t(line % g.nx);
      else base = size_t(line);
      for (int q = 0; q < n; ++q) f[size_t(q)] = field[base + size_t(q) * stride];
      envelope1d(f.data(), n, step * step, d.data(), v.data(), z.data());
      for (int q = 0; q < n; ++q) field[base + size_t(q) * stride] = d[size_t(q)];
    }
  });
}

}  // namespace

std::vector<float> lumenDistance(const LumenVolume& vol) {
  const VoxelGrid& g = vol.grid;
  std::vector<float> out(g.size(), 0.f);
  if (g.size() == 0) return out;
  std::vector<double> field(g.size());
  for (size_t i = 0; i < field.size(); ++i) field[i] = vol.lumen[i] ? kInf : 0.0;
  for (int axis = 0; axis < 3; ++axis) pass(field, g, axis);
  const double big = 1e30;
  for (size_t i = 0; i < field.size(); ++i) out[i] = float(std::sqrt(std::min(field[i], big)));
  return out;
}

double sampleField(const VoxelGrid& g, const std::vector<float>& field, const Eigen::Vector3d& p) {
  if (g.size() == 0) return 0;
  const double fx = std::clamp((p.x() - g.ox) / g.sx, 0.0, double(g.nx - 1));
  const double fy = std::clamp((p.y() - g.oy) / g.sy, 0.0, double(g.ny - 1));
  const double fz = std::clamp((p.z() - g.oz) / g.sz, 0.0, double(g.nz - 1));
  const int x0 = std::min(int(fx), std::max(g.nx - 2, 0)), y0 = std::min(int(fy), std::max(g.ny - 2, 0));
  const int z0 = std::min(int(fz), std::max(g.nz - 2, 0));
  const double tx = fx - x0, ty = fy - y0, tz = fz - z0;
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int x = std::min(x0 + (c & 1), g.nx - 1), y = std::min(y0 + (c >> 1 & 1), g.ny - 1);
    const int z = std::min(z0 + (c >> 2 & 1), g.nz - 1);
    const double w = ((c & 1) ? tx : 1 - tx) * ((c >> 1 & 1) ? ty : 1 - ty) * ((c >> 2 & 1) ? tz : 1 - tz);
    sum += w * field[g.index(x, y, z)];
  }
  return sum;
}

}  // namespace wsi
