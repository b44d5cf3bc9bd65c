#pragma once
// The vessel's centre line as a tree of voxel paths, VMTK's way on the voxel grid: the openings
// of the lumen (where it meets a face at which the data ends) are the end points; minimal paths
// from the root — the opening with the widest lumen at its centre — to every other one, with a
// cost per step of length / distance-to-wall^p, run along the middle of the lumen (Antiga et al.,
// "Robust and objective decomposition and mapping of bifurcating vessels", IEEE TMI 2004, use the
// Voronoi diagram; the voxel grid and the exact distance field do the same job here). Lumen the
// paths' inscribed spheres do not explain (a blind end, a branch whose opening merged with
// another) adds an end point at its far end. Paths that meet form junctions; a side branch shorter
// than a multiple of the radius at its junction is a bulge of the wall and is pruned.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/common/Progress.h"
#include "core/vessel/LumenVolume.h"
#include "core/vessel/VesselParams.h"

namespace wsi {

enum class TreeNodeKind { Opening, Junction, BlindEnd };

struct TreeNode {
  TreeNodeKind kind = TreeNodeKind::Junction;
  size_t voxel = 0;
  Eigen::Vector3d position{0, 0, 0};  // an opening: the centroid of its face region; else the voxel centre
  int face = -1;                      // an opening's Face
  double area = 0;                    // an opening's area (analysis units²)
};

struct TreeSegment {
  int from = -1, to = -1;      // nodes; `from` is on the source's side
  std::vector<size_t> voxels;  // from -> to, both end voxels included
};

struct VoxelTree {
  std::vector<TreeNode> nodes;
  std::vector<TreeSegment> segments;
  int source = -1;  // the node the minimal paths start from
  int pruned = 0;   // side branches removed as bulges
  int degree(int node) const;
};

// An empty tree when the volume holds no lumen. Cancelled.
VoxelTree centrelineTree(const LumenVolume& vol, const std::vector<float>& dist, const VesselAnalysisParams& params,
                         Progress& progress);

// The lumen regions where the volume's open faces cut it (8-connected per face). Exposed for tests.
std::vector<TreeNode> findOpenings(const LumenVolume& vol, const std::vector<float>& dist);

}  // namespace wsi
