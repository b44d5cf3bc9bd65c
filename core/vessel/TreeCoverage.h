#pragma once
// Which lumen the centre-line tree explains: the voxels inside the inscribed spheres of its path
// voxels (radius × coverRadii), continued beyond the faces where the vessel leaves. An unexplained region of at least a
// tube's worth of lumen (volume ≥ π r³, r its largest distance to the wall) may hold a branch; its end point: where it
// meets an open face, its deepest voxel there (an opening merged with another in the face); else its voxel farthest
// along the minimal paths (a blind end). Internal to core/vessel.
#include <vector>

#include "core/vessel/CentrelineTree.h"
#include "core/vessel/MinimalPaths.h"

namespace wsi {

class TreeCoverage {
 public:
  TreeCoverage(const LumenVolume& vol, const std::vector<float>& dist, double coverRadii);
  void add(const VoxelTree& tree);
  // `openStart`/`openEnd`: that end is an opening; the vessel goes on beyond the face, and so do
  // the spheres (along the path's direction there, two radii): a tilted vessel's cut is longer
  // than its radius.
  void add(const TreeSegment& segment, bool openStart, bool openEnd);
  void addSphere(const Eigen::Vector3d& centre, double radius);
  struct Region {
    TreeNode end;
    long voxels = 0;
    double maxDist = 0;  // the largest distance to the wall inside the region
  };
  // Largest first.
  std::vector<Region> unexplained(const MinimalPathField& field) const;

 private:
  const LumenVolume& m_vol;
  const std::vector<float>& m_dist;
  double m_radii;
  std::vector<uint8_t> m_covered;
};

}  // namespace wsi
