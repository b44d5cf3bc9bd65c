// The exact anisotropic distance field against brute force, and sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/vessel/DistanceField.h"

namespace wsi {
namespace {

LumenVolume randomVolume(int nx, int ny, int nz, double fill, uint32_t seed) {
  LumenVolume v;
  v.grid.nx = nx, v.grid.ny = ny, v.grid.nz = nz;
  v.grid.sx = 1.0, v.grid.sy = 1.5, v.grid.sz = 4.0;
  std::mt19937 rng(seed);
  std::bernoulli_distribution lumen(fill);
  v.lumen.resize(v.grid.size());
  for (auto& x : v.lumen) x = lumen(rng);
  return v;
}

TEST(DistanceField, MatchesBruteForceWithAnisotropicSpacing) {
  const LumenVolume v = randomVolume(13, 11, 7, 0.85, 7);
  const VoxelGrid& g = v.grid;
  const std::vector<float> d = lumenDistance(v);
  for (size_t i = 0; i < g.size(); ++i) {
    double best = 1e30;
    for (size_t j = 0; j < g.size(); ++j)
      if (!v.lumen[j]) best = std::min(best, (g.centre(i) - g.centre(j)).norm());
    if (!v.lumen[i]) best = 0;
    ASSERT_NEAR(d[i], best, 1e-4) << "voxel " << i;
  }
}

TEST(DistanceField, OutsideTheGridCountsAsLumen) {
  LumenVolume v = randomVolume(9, 9, 5, 1.0, 1);
  v.lumen[v.grid.index(4, 4, 0)] = 0;  // one background voxel on the bottom face
  const std::vector<float> d = lumenDistance(v);
  EXPECT_NEAR(d[v.grid.index(4, 4, 4)], 16.0, 1e-4);  // straight up: four sections of 4
  EXPECT_NEAR(d[v.grid.index(0, 4, 0)], 4.0, 1e-4);   // along x, spacing 1
  EXPECT_NEAR(sampleField(v.grid, d, v.grid.centre(4, 4, 2) + Eigen::Vector3d(0, 0, 2)), 10.0, 1e-4);
}

}  // namespace
}  // namespace wsi
