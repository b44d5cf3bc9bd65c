#include "core/vessel/MinimalPaths.h"

#include <cmath>
#include <limits>
#include <queue>

namespace wsi {

std::vector<size_t> MinimalPathField::pathTo(size_t end) const {
  std::vector<size_t> out;
  if (end >= cost.size() || !std::isfinite(cost[end])) return out;
  for (size_t i = end;; i = previous[i]) {
    out.push_back(i);
    if (previous[i] == kNone) break;
  }
  return out;
}

double pathLength(const VoxelGrid& g, const std::vector<size_t>& path) {
  double len = 0;
  for (size_t k = 1; k < path.size(); ++k) len += (g.centre(path[k]) - g.centre(path[k - 1])).norm();
  return len;
}

MinimalPathField minimalPaths(const LumenVolume& vol, const std::vector<float>& dist, size_t source, double power,
                              Progress& progress) {
  const VoxelGrid& g = vol.grid;
  MinimalPathField f;
  f.cost.assign(g.size(), std::numeric_limits<float>::infinity());
  f.previous.assign(g.size(), MinimalPathField::kNone);
  if (source >= g.size() || !vol.lumen[source]) return f;
  const double eps = 0.5 * std::min({g.sx, g.sy, g.sz});
  std::vector<float> w(g.size(), 0.f);
  for (size_t i = 0; i < w.size(); ++i)
    if (vol.lumen[i]) w[i] = float(1.0 / std::pow(double(dist[i]) + eps, power));
  struct Step {
    int dx, dy, dz;
    double length;
  };
  std::vector<Step> steps;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx || dy || dz)
          steps.push_back(
              {dx, dy, dz, std::sqrt(dx * dx * g.sx * g.sx + dy * dy * g.sy * g.sy + dz * dz * g.sz * g.sz)});
  using Item = std::pair<float, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  f.cost[source] = 0;
  queue.push({0.f, source});
  long popped = 0;
  while (!queue.empty()) {
    const auto [c, i] = queue.top();
    queue.pop();
    if (c > f.cost[i]) continue;
    if (++popped % 200000 == 0) progress.check();
    int x, y, z;
    g.coords(i, x, y, z);
    const double wi = w[i];
    for (const Step& s : steps) {
      const int X = x + s.dx, Y = y + s.dy, Z = z + s.dz;
      if (X < 0 || Y < 0 || Z < 0 || X >= g.nx || Y >= g.ny || Z >= g.nz) continue;
      const size_t j = g.index(X, Y, Z);
      if (!vol.lumen[j]) continue;
      const float cj = float(c + s.length * 0.5 * (wi + w[j]));
      if (cj < f.cost[j]) f.cost[j] = cj, f.previous[j] = uint32_t(i), queue.push({cj, j});
    }
  }
  return f;
}

}  // namespace wsi
