// Openings of the lumen volume: the lumen regions on the faces where the data ends.
#include <opencv2/imgproc.hpp>

#include "core/vessel/CentrelineTree.h"

namespace wsi {
namespace {

// The face's voxels as a 2D image: (u, v) -> voxel index.
struct FaceView {
  int nu = 0, nv = 0;
  std::vector<size_t> voxel;
};

FaceView faceView(const VoxelGrid& g, int face) {
  FaceView f;
  const int axis = face / 2;
  const int fixed = face % 2 == 0 ? 0 : (axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz) - 1;
  f.nu = axis == 0 ? g.ny : g.nx;
  f.nv = axis == 2 ? g.ny : g.nz;
  f.voxel.resize(size_t(f.nu) * size_t(f.nv));
  for (int v = 0; v < f.nv; ++v)
    for (int u = 0; u < f.nu; ++u) {
      const size_t i = axis == 0 ? g.index(fixed, u, v) : axis == 1 ? g.index(u, fixed, v) : g.index(u, v, fixed);
      f.voxel[size_t(v) * size_t(f.nu) + size_t(u)] = i;
    }
  return f;
}

double faceVoxelArea(const VoxelGrid& g, int face) {
  const int axis = face / 2;
  return axis == 0 ? g.sy * g.sz : axis == 1 ? g.sx * g.sz : g.sx * g.sy;
}

}  // namespace

std::vector<TreeNode> findOpenings(const LumenVolume& vol, const std::vector<float>& dist) {
  std::vector<TreeNode> out;
  const VoxelGrid& g = vol.grid;
  if (g.size() == 0) return out;
  for (int face = 0; face < 6; ++face) {
    if (!vol.open[size_t(face)]) continue;
    const FaceView f = faceView(g, face);
    cv::Mat img(f.nv, f.nu, CV_8U);
    for (size_t k = 0; k < f.voxel.size(); ++k) img.data[k] = vol.lumen[f.voxel[k]] ? 255 : 0;
    cv::Mat labels;
    const int n = cv::connectedComponents(img, labels, 8, CV_32S);
    std::vector<Eigen::Vector3d> sum(size_t(n), Eigen::Vector3d::Zero());
    std::vector<int> count(size_t(n), 0);
    for (size_t k = 0; k < f.voxel.size(); ++k) {
      const int l = reinterpret_cast<const int*>(labels.data)[k];
      if (l > 0) sum[size_t(l)] += g.centre(f.voxel[k]), ++count[size_t(l)];
    }
    for (int l = 1; l < n; ++l) {
      TreeNode o;
      o.kind = TreeNodeKind::Opening;
      o.face = face;
      o.position = sum[size_t(l)] / count[size_t(l)];
      o.area = count[size_t(l)] * faceVoxelArea(g, face);
      // The region's voxel nearest its centroid, preferring the middle of the lumen.
      double best = -1e300;
      for (size_t k = 0; k < f.voxel.size(); ++k) {
        if (reinterpret_cast<const int*>(labels.data)[k] != l) continue;
        const double score = dist[f.voxel[k]] - 2.0 * (g.centre(f.voxel[k]) - o.position).norm();
        if (score > best) best = score, o.voxel = f.voxel[k];
      }
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace wsi
