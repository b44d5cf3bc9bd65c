#pragma once
// The registered lumen masks of one ROI as a voxel volume in physical units, ready for the
// centre-line analysis: cropped to the lumen, reduced in x/y to a voxel budget, each inner section
// voted with its two neighbours (lumen where two of the three have it: one section's fold, tear or
// segmentation slip is not the vessel's shape), the largest 26-connected lumen component kept, and which faces of the
// box are where the data ends (the ROI's edge, the first and last section) — the vessel is open there, not closed by a
// wall.
//
// Voxel (x, y, z) is centred on the mask pixel centre it came from, with the pixel-centre
// convention of core/common/Transform.h (level-0 pixel i centred on i): x = (box0.x + col·downsample
// + (downsample − 1)/2)·xPerPx, z = section·zPerSection (section 1 at z = 0).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/Progress.h"
#include "core/lumen/RegisteredMasks.h"

namespace wsi {

// The length unit of an analysis: µm when the slides' µm/px is known, else level-0 px (z then
// assumes 1 µm per px, as the mesh does, and is reported in sections).
struct AnalysisUnits {
  bool micrometres = true;
  double xPerPx = 1, yPerPx = 1;  // analysis units per level-0 px
  double zPerSection = 4;         // analysis units from one section to the next
};

struct VoxelGrid {
  int nx = 0, ny = 0, nz = 0;
  double sx = 1, sy = 1, sz = 1;  // spacing (analysis units)
  double ox = 0, oy = 0, oz = 0;  // centre of voxel (0, 0, 0)
  size_t size() const { return size_t(nx) * size_t(ny) * size_t(nz); }
  size_t index(int x, int y, int z) const { return (size_t(z) * size_t(ny) + size_t(y)) * size_t(nx) + size_t(x); }
  Eigen::Vector3d centre(int x, int y, int z) const { return {ox + x * sx, oy + y * sy, oz + z * sz}; }
  Eigen::Vector3d centre(size_t i) const;
  void coords(size_t i, int& x, int& y, int& z) const;
  // Calls f(j) for the index j of each of voxel i's 26 neighbours inside the grid (i itself included).
  template <class F>
  void forEachNeighbour(size_t i, F&& f) const {
    int x, y, z;
    coords(i, x, y, z);
    for (int Z = std::max(z - 1, 0); Z <= std::min(z + 1, nz - 1); ++Z)
      for (int Y = std::max(y - 1, 0); Y <= std::min(y + 1, ny - 1); ++Y)
        for (int X = std::max(x - 1, 0); X <= std::min(x + 1, nx - 1); ++X) f(index(X, Y, Z));
  }
};

enum Face { kFaceMinX, kFaceMaxX, kFaceMinY, kFaceMaxY, kFaceMinZ, kFaceMaxZ };

struct LumenVolume {
  VoxelGrid grid;
  std::vector<uint8_t> lumen;  // 1 = lumen (the kept component), 0 = not
  std::array<bool, 6> open{};  // per Face: the data ends there (lumen touching it is an opening)
  int components = 0;          // 26-connected lumen components in the masks; the largest is kept
  long keptVoxels = 0, droppedVoxels = 0;
  int reduction = 1;                        // mask px per voxel in x and y
  int interpolatedSections = 0;             // sections without a mask between two with one (filled: AND of both)
  int firstSection = -1, lastSection = -1;  // mask indices holding lumen (-1: none)
};

// UsageError for masks of the wrong size or type; an empty volume (grid.nz == 0) when no section
// holds any lumen. Cancelled.
LumenVolume buildLumenVolume(const RegisteredMasks& masks, const AnalysisUnits& units, long maxVoxels,
                             Progress& progress);

}  // namespace wsi
