#include "core/vessel/BranchGeometry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/vessel/DistanceField.h"

namespace wsi {

namespace {
// The distance to the wall at centre-line point `p` with unit tangent `t`. Between two sections it
// is read in each section's plane where the centre line crosses it, then interpolated: across the
// sections the lumen is sampled coarsely and a trilinear read would mix in points off the axis of a
// tilted vessel. A vessel running within the sections is read trilinearly.
double radiusAt(const VoxelGrid& g, const std::vector<float>& dist, const Eigen::Vector3d& p,
                const Eigen::Vector3d& t) {
  if (std::abs(t.z()) < 0.2 || g.nz < 2) return sampleField(g, dist, p);
  const double k = std::clamp((p.z() - g.oz) / g.sz, 0.0, double(g.nz - 1));
  const int k0 = std::min(int(k), g.nz - 2);
  double r[2];
  for (int i = 0; i < 2; ++i) {
    const double z = g.oz + (k0 + i) * g.sz;
    r[i] = sampleField(g, dist, p + t * ((z - p.z()) / t.z()));
  }
  const double f = k - k0;
  return (1 - f) * r[0] + f * r[1];
}

}  // namespace

Polyline3 smoothLine(const Polyline3& raw, double typicalRadius, const VoxelGrid& g,
                     const VesselAnalysisParams& params) {
  const double step = 0.5 * std::min({g.sx, g.sy, g.sz});
  const double sigma = std::min(std::max(params.smoothingRadii * typicalRadius, params.minSmoothingSections * g.sz),
                                polylineLength(raw) / 3);
  return resampleByLength(smoothKeepingEnds(resampleByLength(raw, step), step, sigma), std::max(step, g.sz / 2));
}

Polyline3 rawLine(const VoxelTree& t, const TreeSegment& s, const VoxelGrid& g) {
  Polyline3 raw;
  for (size_t v : s.voxels) raw.push_back(g.centre(v));
  raw.front() = t.nodes[size_t(s.from)].position, raw.back() = t.nodes[size_t(s.to)].position;
  return raw;
}

double medianRadius(const TreeSegment& s, const std::vector<float>& dist) {
  std::vector<float> r;
  for (size_t v : s.voxels) r.push_back(dist[v]);
  std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
  return r[r.size() / 2];
}

namespace {

// The unit tangent of `line` at its point nearest `p` (over about one section either side).
Eigen::Vector3d tangentNear(const Polyline3& line, const Eigen::Vector3d& p) {
  size_t k = 0;
  for (size_t i = 1; i < line.size(); ++i)
    if ((line[i] - p).squaredNorm() < (line[k] - p).squaredNorm()) k = i;
  const size_t a = k > 2 ? k - 2 : 0, b = std::min(k + 2, line.size() - 1);
  return a == b ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d((line[b] - line[a]).normalized());
}

// The crossings that agree with their neighbours; a first or last one that does not is replaced
// by where its neighbours put it (an end section moved by an artefact would bend the end).
std::vector<SectionCrossing> consistentCrossings(const std::vector<SectionCrossing>& cross, const VoxelGrid& g,
                                                 Polyline3& control) {
  const std::vector<std::optional<Eigen::Vector3d>> moved = crossingOutliers(cross, 2 * std::max({g.sx, g.sy, g.sz}));
  std::vector<SectionCrossing> kept;
  for (size_t i = 0; i < cross.size(); ++i)
    if (!moved[i]) kept.push_back(cross[i]);
  const auto onPlane = [](const Eigen::Vector3d& p, const SectionCrossing& c) {
    return std::abs(p.z() - c.centroid.z()) < 1e-6;
  };
  if (!cross.empty() && moved.front() && onPlane(control.front(), cross.front())) control.front() = *moved.front();
  if (!cross.empty() && moved.back() && onPlane(control.back(), cross.back())) control.back() = *moved.back();
  return kept;
}

}  // namespace

// Where the branch crosses sections, the line runs through the crossings' centroids and the radius
// is theirs (median of three along the branch, interpolated between); elsewhere the inscribed
// sphere's.
VesselBranch branchFrom(const Polyline3& line, const std::vector<SectionCrossing>& allCrossings, double typical,
                        const VoxelGrid& g, const std::vector<float>& dist, const VesselAnalysisParams& params) {
  VesselBranch br;
  const double len = polylineLength(line);
  Polyline3 pts = line;
  std::vector<std::pair<double, double>> radii;  // (fraction along, radius)
  Polyline3 ends{line.front(), line.back()};
  const std::vector<SectionCrossing> cross = consistentCrossings(allCrossings, g, ends);
  if (!cross.empty()) {
    Polyline3 control{ends.front()};
    for (const auto& c : cross)
      if (c.along > 1e-6 && c.along < len - 1e-6) control.push_back(c.centroid);
    control.push_back(ends.back());
    pts = smoothLine(control, typical, g, params);
    std::vector<double> r;
    for (const auto& c : cross) r.push_back(crossingRadius(c, tangentNear(pts, c.centroid)));
    for (size_t i = 0; i < cross.size(); ++i) {
      double m[3] = {r[i > 0 ? i - 1 : i], r[i], r[std::min(i + 1, r.size() - 1)]};
      std::sort(m, m + 3);
      radii.emplace_back(len > 0 ? cross[i].along / len : 0, m[1]);
    }
  }
  const double newLen = polylineLength(pts);
  double along = 0;
  br.minRadius = 1e300;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) along += (pts[i] - pts[i - 1]).norm();
    double r;
    if (!radii.empty()) {
      const double f = newLen > 0 ? along / newLen : 0;
      const auto hi = std::lower_bound(radii.begin(), radii.end(), std::make_pair(f, -1e300));
      if (hi == radii.begin()) r = radii.front().second;
      else if (hi == radii.end()) r = radii.back().second;
      else
        r = std::prev(hi)->second + (hi->second - std::prev(hi)->second) * (f - std::prev(hi)->first) /
                                        std::max(hi->first - std::prev(hi)->first, 1e-12);
    } else {
      const Eigen::Vector3d tangent = (pts[std::min(i + 1, pts.size() - 1)] - pts[i > 0 ? i - 1 : 0]).normalized();
      r = radiusAt(g, dist, pts[i], tangent);
    }
    br.points.push_back({pts[i], r});
    br.meanRadius += r, br.minRadius = std::min(br.minRadius, r), br.maxRadius = std::max(br.maxRadius, r);
  }
  br.meanRadius /= double(br.points.size());
  br.length = newLen;
  return br;
}

}  // namespace wsi
