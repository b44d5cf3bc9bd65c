#pragma once
// Minimal paths through the lumen from one voxel (Dijkstra on the 26-neighbour voxel graph): the
// cost of a step is its length times the mean of 1 / (distance-to-wall + eps)^power at its ends,
// so the cheapest path keeps to the middle of the lumen. Internal to core/vessel.
#include <cstdint>
#include <vector>

#include "core/common/Progress.h"
#include "core/vessel/LumenVolume.h"

namespace wsi {

struct MinimalPathField {
  std::vector<float> cost;         // from the source; +inf where unreachable (and outside the lumen)
  std::vector<uint32_t> previous;  // the neighbour towards the source; kNone at the source
  static constexpr uint32_t kNone = 0xffffffffu;
  // Voxels from `end` back to the source (both included); empty when `end` is unreachable.
  std::vector<size_t> pathTo(size_t end) const;
};

MinimalPathField minimalPaths(const LumenVolume& vol, const std::vector<float>& dist, size_t source, double power,
                              Progress& progress);

// Euclidean length of a voxel path (analysis units).
double pathLength(const VoxelGrid& g, const std::vector<size_t>& path);

}  // namespace wsi
