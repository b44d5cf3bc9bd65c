#include "core/vessel/SectionCrossings.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wsi {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Crossing {
  size_t line = 0;
  double along = 0;
  Eigen::Vector3d position{0, 0, 0}, tangent{0, 0, 1};
  cv::Point pixel{-1, -1};
  int label = 0;
  double area = 0, sx = 0, sy = 0;
};

std::vector<Crossing> crossingsOf(size_t index, const Polyline3& p, const VoxelGrid& g, int plane, double minTz) {
  std::vector<Crossing> out;
  const double z = g.oz + plane * g.sz;
  double along = 0;
  for (size_t k = 1; k < p.size(); ++k) {
    const Eigen::Vector3d a = p[k - 1], b = p[k];
    const double seg = (b - a).norm();
    if ((a.z() - z) * (b.z() - z) <= 0 && a.z() != b.z() && !(k > 1 && a.z() == z)) {
      const double t = (z - a.z()) / (b.z() - a.z());
      Crossing c;
      c.line = index;
      c.along = along + t * seg;
      c.position = a + t * (b - a);
      c.tangent = (b - a).normalized();
      if (std::abs(c.tangent.z()) >= minTz) out.push_back(c);
    }
    along += seg;
  }
  return out;
}

// The lumen piece under each crossing (nearest lumen pixel within two pixels), else label 0.
void locate(std::vector<Crossing>& cs, const cv::Mat& labels, const VoxelGrid& g) {
  for (auto& c : cs) {
    const int x0 = int(std::lround((c.position.x() - g.ox) / g.sx)),
              y0 = int(std::lround((c.position.y() - g.oy) / g.sy));
    double best = 1e30;
    for (int y = y0 - 2; y <= y0 + 2; ++y)
      for (int x = x0 - 2; x <= x0 + 2; ++x) {
        if (x < 0 || y < 0 || x >= labels.cols || y >= labels.rows || labels.at<int>(y, x) == 0) continue;
        const double d = (x - x0) * (x - x0) + (y - y0) * (y - y0);
        if (d < best) best = d, c.pixel = {x, y}, c.label = labels.at<int>(y, x);
      }
  }
}

// Each lumen pixel of a piece with crossings goes to the nearest crossing in that piece.
void partition(std::vector<Crossing>& cs, const cv::Mat& labels, const VoxelGrid& g) {
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const Eigen::Vector2d p(g.ox + x * g.sx, g.oy + y * g.sy);
      Crossing* best = nullptr;
      double bestD = 1e300;
      for (auto& c : cs) {
        if (c.label != l) continue;
        const double d = (p - c.position.head<2>()).squaredNorm();
        if (d < bestD) bestD = d, best = &c;
      }
      if (best) best->area += 1, best->sx += p.x(), best->sy += p.y();
    }
}

}  // namespace

std::vector<std::optional<Eigen::Vector3d>> crossingOutliers(const std::vector<SectionCrossing>& c, double tolerance) {
  const size_t n = c.size();
  std::vector<std::optional<Eigen::Vector3d>> out(n);
  if (n < 4) return out;
  std::vector<Eigen::Vector3d> predicted(n);
  std::vector<double> residual(n);
  for (size_t i = 0; i < n; ++i) {
    // Least-squares line x(z), y(z) through the neighbours.
    double sw = 0, sz = 0, szz = 0;
    Eigen::Vector2d sp(0, 0), szp(0, 0);
    for (size_t j = i > 3 ? i - 3 : 0; j <= std::min(n - 1, i + 3); ++j) {
      if (j == i) continue;
      const double z = c[j].centroid.z();
      sw += 1, sz += z, szz += z * z, sp += c[j].centroid.head<2>(), szp += z * c[j].centroid.head<2>();
    }
    const double det = sw * szz - sz * sz, z = c[i].centroid.z();
    const Eigen::Vector2d slope =
        std::abs(det) > 1e-12 ? Eigen::Vector2d((sw * szp - sz * sp) / det) : Eigen::Vector2d(0, 0);
    const Eigen::Vector2d at = (sp - slope * sz) / sw + slope * z;
    predicted[i] = {at.x(), at.y(), z};
    residual[i] = (c[i].centroid.head<2>() - at).norm();
  }
  std::vector<double> sorted = residual;
  std::nth_element(sorted.begin(), sorted.begin() + long(n / 2), sorted.end());
  const double limit = std::max(tolerance, 4 * 1.4826 * sorted[n / 2]);
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) count += residual[i] > limit;
  if (3 * count > n) return out;
  for (size_t i = 0; i < n; ++i)
    if (residual[i] > limit) out[i] = predicted[i];
  return out;
}

double crossingRadius(const SectionCrossing& c, const Eigen::Vector3d& t) {
  return std::sqrt(c.area * std::abs(t.z()) / kPi);
}

std::vector<std::vector<SectionCrossing>> sectionCrossings(const std::vector<Polyline3>& lines, const LumenVolume& vol,
                                                           double minTz) {
  const VoxelGrid& g = vol.grid;
  std::vector<std::vector<SectionCrossing>> out(lines.size());
  for (int z = 0; z < g.nz; ++z) {
    std::vector<Crossing> cs;
    for (size_t i = 0; i < lines.size(); ++i) {
      const std::vector<Crossing> c = crossingsOf(i, lines[i], g, z, minTz);
      cs.insert(cs.end(), c.begin(), c.end());
    }
    if (cs.empty()) continue;
    const cv::Mat plane(g.ny, g.nx, CV_8U,
                        const_cast<uint8_t*>(vol.lumen.data() + size_t(z) * size_t(g.nx) * size_t(g.ny)));
    cv::Mat labels;
    cv::connectedComponents(plane, labels, 8, CV_32S);
    locate(cs, labels, g);
    partition(cs, labels, g);
    for (const auto& c : cs) {
      if (c.label == 0 || c.area <= 0) continue;
      SectionCrossing s;
      s.plane = z;
      s.along = c.along;
      s.centroid = {c.sx / c.area, c.sy / c.area, g.oz + z * g.sz};
      s.area = c.area * g.sx * g.sy;
      out[c.line].push_back(s);
    }
  }
  for (auto& v : out)
    std::sort(v.begin(), v.end(), [](const SectionCrossing& a, const SectionCrossing& b) { return a.along < b.along; });
  return out;
}

}  // namespace wsi
