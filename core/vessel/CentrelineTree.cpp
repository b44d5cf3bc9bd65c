#include "core/vessel/CentrelineTree.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/vessel/MinimalPaths.h"
#include "core/vessel/TreeCoverage.h"

namespace wsi {

int VoxelTree::degree(int node) const {
  int d = 0;
  for (const auto& s : segments) d += (s.from == node) + (s.to == node);
  return d;
}

namespace {

// Adds minimal paths to the tree: a path runs from its end voxel back to the source and joins the
// tree at the first voxel it shares with it (a node, or a new junction splitting a segment).
class TreeBuilder {
 public:
  explicit TreeBuilder(const VoxelGrid& g) : m_g(g) {}
  VoxelTree tree;

  int addNode(const TreeNode& n) {
    tree.nodes.push_back(n);
    return int(tree.nodes.size()) - 1;
  }
  bool onTree(size_t voxel) const { return m_where.count(voxel) > 0 || voxel == tree.nodes[size_t(tree.source)].voxel; }

  // Returns the new segment's index, or -1 when the end voxel already lies on the tree.
  int addPath(int endNode, const std::vector<size_t>& path) {
    size_t k = 0;
    while (k < path.size() && !onTree(path[k])) ++k;
    if (k == 0 || k == path.size()) return -1;
    const int junction = nodeAt(path[k]);
    TreeSegment s{junction, endNode, {}};
    for (size_t q = k + 1; q-- > 0;) s.voxels.push_back(path[q]);
    return push(std::move(s));
  }

 private:
  int push(TreeSegment s) {
    const int id = int(tree.segments.size());
    for (size_t q = 0; q < s.voxels.size(); ++q) m_where[s.voxels[q]] = {id, q};
    tree.segments.push_back(std::move(s));
    return id;
  }

  int nodeAt(size_t voxel) {
    const auto it = m_where.find(voxel);
    if (it == m_where.end()) return tree.source;
    const auto [seg, pos] = it->second;
    const TreeSegment s = tree.segments[size_t(seg)];
    if (pos == 0) return s.from;
    if (pos + 1 == s.voxels.size()) return s.to;
    TreeNode j;
    j.kind = TreeNodeKind::Junction;
    j.voxel = voxel;
    j.position = m_g.centre(voxel);
    const int jn = addNode(j);
    TreeSegment tail{jn, s.to, std::vector<size_t>(s.voxels.begin() + long(pos), s.voxels.end())};
    tree.segments[size_t(seg)].voxels.resize(pos + 1);
    tree.segments[size_t(seg)].to = jn;
    push(std::move(tail));
    return jn;
  }

  const VoxelGrid& m_g;
  std::unordered_map<size_t, std::pair<int, size_t>> m_where;  // voxel -> (segment, position)
};

size_t argmaxFinite(const std::vector<float>& v) {
  size_t best = 0;
  float bestValue = -1;
  for (size_t i = 0; i < v.size(); ++i)
    if (std::isfinite(v[i]) && v[i] > bestValue) bestValue = v[i], best = i;
  return best;
}

TreeNode blindEnd(const VoxelGrid& g, size_t voxel) {
  TreeNode n;
  n.kind = TreeNodeKind::BlindEnd;
  n.voxel = voxel;
  n.position = g.centre(voxel);
  return n;
}

// The source: the opening with the widest lumen at its central voxel (the one nearest its centroid,
// deep in the lumen). Not the largest opening: a branch that leaves its parent at a shallow angle
// can still be joined to it at the last section, and that opening — the pair's, the largest — has
// its centre between the two lumens (rooted there, the junction came out on that face). Without
// openings, one end of the lumen's longest minimal path.
TreeNode chooseSource(const LumenVolume& vol, const std::vector<float>& dist, const std::vector<TreeNode>& openings,
                      double power, Progress& progress) {
  if (!openings.empty())
    return *std::max_element(openings.begin(), openings.end(),
                             [&](const TreeNode& a, const TreeNode& b) { return dist[a.voxel] < dist[b.voxel]; });
  size_t centre = 0;
  for (size_t i = 0; i < dist.size(); ++i)
    if (dist[i] > dist[centre]) centre = i;
  return blindEnd(vol.grid, argmaxFinite(minimalPaths(vol, dist, centre, power, progress).cost));
}

double segmentLength(const VoxelGrid& g, const TreeSegment& s) { return pathLength(g, s.voxels); }

// Joins the two segments of every junction left with two.
void mergeChains(VoxelTree& t) {
  for (int n = 0; n < int(t.nodes.size()); ++n) {
    if (t.nodes[size_t(n)].kind != TreeNodeKind::Junction || t.degree(n) != 2) continue;
    const auto in = std::find_if(t.segments.begin(), t.segments.end(), [n](const TreeSegment& s) { return s.to == n; });
    const auto out =
        std::find_if(t.segments.begin(), t.segments.end(), [n](const TreeSegment& s) { return s.from == n; });
    if (in == t.segments.end() || out == t.segments.end()) continue;
    in->voxels.insert(in->voxels.end(), out->voxels.begin() + 1, out->voxels.end());
    in->to = out->to;
    t.segments.erase(out);
  }
}

void prune(VoxelTree& t, const VoxelGrid& g, const std::vector<float>& dist, double radii) {
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t k = 0; k < t.segments.size(); ++k) {
      const TreeSegment& s = t.segments[k];
      if (t.degree(s.to) != 1 || t.degree(s.from) < 2) continue;
      if (segmentLength(g, s) >= radii * dist[t.nodes[size_t(s.from)].voxel]) continue;
      t.segments.erase(t.segments.begin() + long(k));
      ++t.pruned, changed = true;
      mergeChains(t);
      break;
    }
  }
}

// Drops the nodes no segment uses (a source alone is kept) and renumbers the rest.
void compact(VoxelTree& t) {
  std::vector<int> id(t.nodes.size(), -1);
  std::vector<TreeNode> kept;
  for (int n = 0; n < int(t.nodes.size()); ++n)
    if (t.degree(n) > 0 || n == t.source) id[size_t(n)] = int(kept.size()), kept.push_back(t.nodes[size_t(n)]);
  for (auto& s : t.segments) s.from = id[size_t(s.from)], s.to = id[size_t(s.to)];
  t.source = id[size_t(t.source)];
  t.nodes = std::move(kept);
}

}  // namespace

VoxelTree centrelineTree(const LumenVolume& vol, const std::vector<float>& dist, const VesselAnalysisParams& params,
                         Progress& progress) {
  const VoxelGrid& g = vol.grid;
  TreeBuilder b(g);
  if (vol.keptVoxels == 0) return b.tree;
  std::vector<TreeNode> openings = findOpenings(vol, dist);
  // A speck of lumen on a face is not a vessel leaving the volume.
  double widest = 0;
  for (const auto& o : openings) widest = std::max(widest, double(dist[o.voxel]));
  openings.erase(
      std::remove_if(openings.begin(), openings.end(),
                     [&](const TreeNode& o) { return dist[o.voxel] < params.minBranchRadiusRatio * widest; }),
      openings.end());
  const TreeNode source = chooseSource(vol, dist, openings, params.costPower, progress);
  b.tree.source = b.addNode(source);
  progress.report(ProgressStage::CentreLine, 1, 4, "minimal paths");
  const MinimalPathField field = minimalPaths(vol, dist, source.voxel, params.costPower, progress);
  // The other openings, farthest first: the first one makes the trunk.
  std::vector<std::pair<double, std::vector<size_t>>> paths;
  for (const TreeNode& o : openings) {
    if (o.voxel == source.voxel) continue;
    std::vector<size_t> p = field.pathTo(o.voxel);
    if (!p.empty()) paths.emplace_back(pathLength(g, p), std::move(p));
    if (int(paths.size()) + 1 >= params.maxEndpoints) break;
  }
  std::sort(paths.begin(), paths.end(), [](const auto& a, const auto& c) { return a.first > c.first; });
  for (const auto& lengthAndPath : paths) {
    const std::vector<size_t>& p = lengthAndPath.second;  // clang 14 cannot capture a structured binding
    const auto o =
        std::find_if(openings.begin(), openings.end(), [&](const TreeNode& n) { return n.voxel == p.front(); });
    const int node = b.addNode(*o);
    if (b.addPath(node, p) < 0) b.tree.nodes.pop_back();
  }
  progress.report(ProgressStage::CentreLine, 2, 4, "unexplained lumen");
  TreeCoverage cover(vol, dist, params.coverRadii);
  cover.add(b.tree);
  for (int ends = int(b.tree.nodes.size()); ends < params.maxEndpoints; ++ends) {
    int seg = -1;
    for (const auto& region : cover.unexplained(field)) {
      // A branch, not a crevice of the wall: the region holds a tube of a fair part of the radius
      // where its path would join the tree.
      const std::vector<size_t> path = field.pathTo(region.end.voxel);
      const auto join = std::find_if(path.begin(), path.end(), [&](size_t v) { return b.onTree(v); });
      if (join == path.end() || region.maxDist < params.minBranchRadiusRatio * dist[*join]) continue;
      const int node = b.addNode(region.end);
      seg = b.addPath(node, path);
      if (seg >= 0) break;
      b.tree.nodes.pop_back();
    }
    if (seg < 0) break;
    const TreeSegment& added = b.tree.segments[size_t(seg)];
    cover.add(added, false, b.tree.nodes[size_t(added.to)].kind == TreeNodeKind::Opening);
  }
  progress.report(ProgressStage::CentreLine, 3, 4, "pruning");
  prune(b.tree, g, dist, params.pruneRadii);
  mergeChains(b.tree);
  compact(b.tree);
  return b.tree;
}

}  // namespace wsi
