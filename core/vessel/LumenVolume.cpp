#include "core/vessel/LumenVolume.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {

Eigen::Vector3d VoxelGrid::centre(size_t i) const {
  int x, y, z;
  coords(i, x, y, z);
  return centre(x, y, z);
}

void VoxelGrid::coords(size_t i, int& x, int& y, int& z) const {
  x = int(i % size_t(nx));
  const size_t r = i / size_t(nx);
  y = int(r % size_t(ny));
  z = int(r / size_t(ny));
}

namespace {

void checkMasks(const RegisteredMasks& m) {
  const cv::Size want = m.maskSize();
  for (size_t k = 0; k < m.sections.size(); ++k) {
    const cv::Mat& s = m.sections[k];
    if (s.empty()) continue;
    if (s.type() != CV_8UC1 || s.size() != want)
      throw UsageError("vessel analysis", "mask of section " + std::to_string(k + 1) + " is not " +
                                              std::to_string(want.width) + "x" + std::to_string(want.height) +
                                              " CV_8UC1");
  }
}

// The section masks to stack: leading and trailing sections without a mask dropped, a missing one
// between two present ones filled with the AND of its nearest present neighbours.
std::vector<cv::Mat> presentSections(const RegisteredMasks& m, int& first, int& interpolated) {
  std::vector<int> present;
  for (int k = 0; k < int(m.sections.size()); ++k)
    if (!m.sections[size_t(k)].empty()) present.push_back(k);
  std::vector<cv::Mat> out;
  first = present.empty() ? 0 : present.front();
  for (size_t i = 0; i < present.size(); ++i) {
    out.push_back(m.sections[size_t(present[i])]);
    if (i + 1 == present.size()) break;
    for (int k = present[i] + 1; k < present[i + 1]; ++k, ++interpolated)
      out.push_back(m.sections[size_t(present[i])] & m.sections[size_t(present[i + 1])]);
  }
  return out;
}

cv::Rect lumenBounds(const std::vector<cv::Mat>& s, int& k0, int& k1) {
  cv::Rect box;
  k0 = -1, k1 = -1;
  for (int k = 0; k < int(s.size()); ++k) {
    const cv::Rect b = cv::boundingRect(s[size_t(k)]);
    if (b.area() == 0) continue;
    box = box.area() == 0 ? b : (box | b);
    if (k0 < 0) k0 = k;
    k1 = k;
  }
  return box;
}

// Mask px block (x·f … x·f+f-1) is lumen when at least half of its pixels are.
void reduceInto(const cv::Mat& mask, const cv::Rect& crop, int f, uint8_t* out, int nx, int ny) {
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const cv::Rect b = cv::Rect(crop.x + x * f, crop.y + y * f, f, f) & crop;
      int on = 0;
      for (int yy = b.y; yy < b.br().y; ++yy) {
        const uint8_t* p = mask.ptr<uint8_t>(yy);
        for (int xx = b.x; xx < b.br().x; ++xx) on += p[xx] != 0;
      }
      out[size_t(y) * size_t(nx) + size_t(x)] = uint8_t(2 * on >= b.area() && on > 0);
    }
}

// Marks the 26-connected component of `seed` (value 1) with `to`; returns its size.
long flood(std::vector<uint8_t>& v, const VoxelGrid& g, size_t seed, uint8_t from, uint8_t to) {
  std::deque<size_t> queue{seed};
  v[seed] = to;
  long n = 0;
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    ++n;
    g.forEachNeighbour(i, [&](size_t j) {
      if (v[j] == from) v[j] = to, queue.push_back(j);
    });
  }
  return n;
}

void keepLargestComponent(LumenVolume& vol, Progress& progress) {
  std::vector<std::pair<long, size_t>> comps;  // (size, seed)
  for (size_t i = 0; i < vol.lumen.size(); ++i)
    if (vol.lumen[i] == 1) {
      comps.emplace_back(flood(vol.lumen, vol.grid, i, 1, 2), i);
      progress.check();
    }
  vol.components = int(comps.size());
  if (comps.empty()) return;
  const auto best = std::max_element(comps.begin(), comps.end());
  for (const auto& [n, seed] : comps) {
    if (seed == best->second) continue;
    flood(vol.lumen, vol.grid, seed, 2, 0);
    vol.droppedVoxels += n;
  }
  vol.keptVoxels = best->first;
  for (auto& v : vol.lumen) v = v == 2;
}

// Lumen where at least two of the section and its two neighbours have it: a defect of one section
// (a fold or tear through the lumen, a segmentation slip) neither cuts the vessel nor adds a spur.
// The first and last section keep their own pixels.
void sectionMajority(std::vector<uint8_t>& v, const VoxelGrid& g) {
  if (g.nz < 3) return;
  const size_t plane = size_t(g.nx) * size_t(g.ny);
  std::vector<uint8_t> out(v);
  for (int z = 1; z + 1 < g.nz; ++z)
    for (size_t i = 0; i < plane; ++i) {
      const size_t k = size_t(z) * plane + i;
      out[k] = uint8_t(v[k - plane] + v[k] + v[k + plane] >= 2);
    }
  v.swap(out);
}

}  // namespace

LumenVolume buildLumenVolume(const RegisteredMasks& masks, const AnalysisUnits& units, long maxVoxels,
                             Progress& progress) {
  checkMasks(masks);
  LumenVolume vol;
  int first = 0;
  const std::vector<cv::Mat> s = presentSections(masks, first, vol.interpolatedSections);
  int k0 = -1, k1 = -1;
  const cv::Rect bounds = lumenBounds(s, k0, k1);
  if (k0 < 0) return vol;
  vol.firstSection = first + k0, vol.lastSection = first + k1;
  // One background voxel of margin where the data goes on (inside the ROI, between sections).
  const cv::Size size = masks.maskSize();
  const auto cropWith = [&](int m) {
    return cv::Rect(bounds.x - m, bounds.y - m, bounds.width + 2 * m, bounds.height + 2 * m) & cv::Rect({}, size);
  };
  const int z0 = std::max(0, k0 - 1), z1 = std::min(int(s.size()) - 1, k1 + 1), nz = z1 - z0 + 1;
  int f = 1;
  while (double((cropWith(f).width + f - 1) / f) * double((cropWith(f).height + f - 1) / f) * nz > double(maxVoxels))
    ++f;
  const cv::Rect crop = cropWith(f);
  VoxelGrid& g = vol.grid;
  g.nx = (crop.width + f - 1) / f, g.ny = (crop.height + f - 1) / f, g.nz = nz;
  const double ds = masks.downsample * f;
  g.sx = ds * units.xPerPx, g.sy = ds * units.yPerPx, g.sz = units.zPerSection;
  // Pixel centres as core/common/Transform.h has them: px j of step s on level-0 s·j + (s − 1)/2.
  const double d = masks.downsample;
  g.ox = (masks.box0.x + d * (crop.x + 0.5 * (f - 1)) + 0.5 * (d - 1)) * units.xPerPx;
  g.oy = (masks.box0.y + d * (crop.y + 0.5 * (f - 1)) + 0.5 * (d - 1)) * units.yPerPx;
  g.oz = (first + z0) * units.zPerSection;
  vol.reduction = f;
  vol.open = {crop.x == 0, crop.br().x == size.width, crop.y == 0, crop.br().y == size.height,
              k0 == 0,     k1 == int(s.size()) - 1};
  vol.lumen.assign(g.size(), 0);
  const size_t plane = size_t(g.nx) * size_t(g.ny);
  for (int z = 0; z < nz; ++z) {
    progress.report(ProgressStage::VesselVolume, z, nz);
    reduceInto(s[size_t(z0 + z)], crop, f, vol.lumen.data() + size_t(z) * plane, g.nx, g.ny);
  }
  sectionMajority(vol.lumen, g);
  keepLargestComponent(vol, progress);
  return vol;
}

}  // namespace wsi
