#include "core/vessel/TreeCoverage.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace wsi {

TreeCoverage::TreeCoverage(const LumenVolume& vol, const std::vector<float>& dist, double coverRadii)
    : m_vol(vol), m_dist(dist), m_radii(coverRadii), m_covered(vol.grid.size(), 0) {}

void TreeCoverage::add(const VoxelTree& tree) {
  if (tree.source >= 0) {
    const size_t v = tree.nodes[size_t(tree.source)].voxel;
    addSphere(m_vol.grid.centre(v), m_radii * m_dist[v]);
  }
  for (const auto& s : tree.segments)
    add(s, tree.nodes[size_t(s.from)].kind == TreeNodeKind::Opening,
        tree.nodes[size_t(s.to)].kind == TreeNodeKind::Opening);
}

void TreeCoverage::add(const TreeSegment& segment, bool openStart, bool openEnd) {
  // Spheres overlap heavily along a path: mark one every quarter radius.
  const VoxelGrid& g = m_vol.grid;
  const auto& vox = segment.voxels;
  Eigen::Vector3d last(1e300, 1e300, 1e300);
  for (size_t k = 0; k < vox.size(); ++k) {
    const Eigen::Vector3d c = g.centre(vox[k]);
    if (k + 1 < vox.size() && (c - last).norm() < 0.25 * m_dist[vox[k]]) continue;
    addSphere(c, m_radii * m_dist[vox[k]]);
    last = c;
  }
  // Beyond an opening: on along the direction over the last radius of path.
  const auto extend = [&](size_t endIndex, int step) {
    const double r = m_dist[vox[endIndex]];
    const Eigen::Vector3d end = g.centre(vox[endIndex]);
    size_t k = endIndex;
    while (k + step < vox.size() && (g.centre(vox[k]) - end).norm() < r) k += size_t(step);
    const Eigen::Vector3d dir = (end - g.centre(vox[k])).normalized();
    if (!dir.allFinite()) return;
    for (double t = 0.25 * r; t <= 2 * r; t += 0.25 * r) addSphere(end + t * dir, m_radii * r);
  };
  if (vox.size() < 2) return;
  if (openStart) extend(0, 1);
  if (openEnd) extend(vox.size() - 1, -1);
}

void TreeCoverage::addSphere(const Eigen::Vector3d& centre, double r) {
  const VoxelGrid& g = m_vol.grid;
  const double r2 = r * r;
  const double fx = (centre.x() - g.ox) / g.sx, fy = (centre.y() - g.oy) / g.sy, fz = (centre.z() - g.oz) / g.sz;
  const int x0 = std::max(0, int(std::floor(fx - r / g.sx))), x1 = std::min(g.nx - 1, int(std::ceil(fx + r / g.sx)));
  const int y0 = std::max(0, int(std::floor(fy - r / g.sy))), y1 = std::min(g.ny - 1, int(std::ceil(fy + r / g.sy)));
  const int z0 = std::max(0, int(std::floor(fz - r / g.sz))), z1 = std::min(g.nz - 1, int(std::ceil(fz + r / g.sz)));
  for (int Z = z0; Z <= z1; ++Z)
    for (int Y = y0; Y <= y1; ++Y) {
      const double dyz = std::pow(g.oy + Y * g.sy - centre.y(), 2) + std::pow(g.oz + Z * g.sz - centre.z(), 2);
      if (dyz > r2) continue;
      for (int X = x0; X <= x1; ++X)
        if (dyz + std::pow(g.ox + X * g.sx - centre.x(), 2) <= r2) m_covered[g.index(X, Y, Z)] = 1;
    }
}

namespace {

constexpr double kPi = 3.14159265358979323846;

bool onOpenFace(const LumenVolume& vol, size_t i, int& face) {
  const VoxelGrid& g = vol.grid;
  int x, y, z;
  g.coords(i, x, y, z);
  const int at[6] = {x == 0, x == g.nx - 1, y == 0, y == g.ny - 1, z == 0, z == g.nz - 1};
  for (face = 0; face < 6; ++face)
    if (at[face] && vol.open[size_t(face)]) return true;
  face = -1;
  return false;
}

struct RegionScan {
  long voxels = 0;
  double maxDist = 0;
  size_t far = 0, faceBest = 0;
  int face = -1;
  float farCost = -1, faceDist = -1;
};

}  // namespace

std::vector<TreeCoverage::Region> TreeCoverage::unexplained(const MinimalPathField& field) const {
  const VoxelGrid& g = m_vol.grid;
  const double voxelVolume = g.sx * g.sy * g.sz;
  std::vector<uint8_t> seen(g.size(), 0);
  std::vector<Region> out;
  for (size_t s = 0; s < g.size(); ++s) {
    if (!m_vol.lumen[s] || m_covered[s] || seen[s] || !std::isfinite(field.cost[s])) continue;
    RegionScan r;
    std::deque<size_t> queue{s};
    seen[s] = 1;
    while (!queue.empty()) {
      const size_t i = queue.front();
      queue.pop_front();
      ++r.voxels;
      r.maxDist = std::max(r.maxDist, double(m_dist[i]));
      if (field.cost[i] > r.farCost) r.farCost = field.cost[i], r.far = i;
      int face;
      if (onOpenFace(m_vol, i, face) && m_dist[i] > r.faceDist) r.faceDist = m_dist[i], r.faceBest = i, r.face = face;
      g.forEachNeighbour(i, [&](size_t j) {
        if (m_vol.lumen[j] && !m_covered[j] && !seen[j]) seen[j] = 1, queue.push_back(j);
      });
    }
    if (double(r.voxels) * voxelVolume < kPi * std::pow(r.maxDist, 3)) continue;
    Region reg;
    reg.end.kind = r.face >= 0 ? TreeNodeKind::Opening : TreeNodeKind::BlindEnd;
    reg.end.voxel = r.face >= 0 ? r.faceBest : r.far;
    reg.end.face = r.face;
    reg.end.position = g.centre(reg.end.voxel);
    reg.voxels = r.voxels, reg.maxDist = r.maxDist;
    out.push_back(reg);
  }
  std::sort(out.begin(), out.end(), [](const Region& a, const Region& b) { return a.voxels > b.voxels; });
  return out;
}

}  // namespace wsi
