#include "core/synth/TissueField.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core/utility.hpp>

namespace wsi::synth {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGridStep = 16.0;  // px between coarse grid nodes
inline float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}
}  // namespace

TissueField::TissueField(const TissueBlock& block, double zUm, uint64_t sectionSeed)
    : m_fine(9, 3, block.params().seed * 31 + 1), m_medium(9, 10, block.params().seed * 31 + 2) {
  m_offX = int(mix64(sectionSeed) & 511u);
  m_offY = int(mix64(sectionSeed + 1) & 511u);
  buildGrid(block, zUm);
  buildNuclei(block, zUm);
}

void TissueField::buildGrid(const TissueBlock& block, double z) {
  const TissueOutline& o = block.outline();
  const double rMax = o.maxRadius() * 1.1 + 64, s = block.side(), mpp = block.params().mpp;
  const uint64_t seed = block.params().seed;
  m_x0 = float(o.cx - rMax), m_y0 = float(o.cy - rMax), m_inv = float(1.0 / kGridStep);
  m_nx = m_ny = int(std::ceil(2 * rMax / kGridStep)) + 2;
  m_grid.assign(size_t(m_nx) * m_ny, FieldSample{});
  const double fibrePeriod = 20.0 / mpp, zPx = z / mpp;
  cv::parallel_for_(cv::Range(0, m_ny), [&](const cv::Range& r) {
    for (int j = r.start; j < r.end; ++j)
      for (int i = 0; i < m_nx; ++i) {
        const double x = m_x0 + i * kGridStep, y = m_y0 + j * kGridStep, dx = x - o.cx, dy = y - o.cy;
        FieldSample& f = m_grid[size_t(j) * m_nx + i];
        f.sdf = float(o.radius(std::atan2(dy, dx), z) - std::hypot(dx, dy));
        f.sdf += float(24.0 / mpp * (valueNoise3(x, y, zPx, 60.0 / mpp, seed + 7) - 0.5));
        f.tone = 0.45f * valueNoise3(x, y, zPx, s / 5, seed + 1) + 0.35f * valueNoise3(x, y, zPx, 120 / mpp, seed + 2) +
                 0.2f * valueNoise3(x, y, zPx, 35 / mpp, seed + 3);
        const float e =
            0.7f * valueNoise3(x, y, zPx, 260 / mpp, seed + 4) + 0.3f * valueNoise3(x, y, zPx, 70 / mpp, seed + 5);
        f.epi = smoothstep(0.55f, 0.62f, e);
        const double ang = 2 * kPi * valueNoise3(x, y, zPx, s / 3, seed + 6);
        f.phase =
            float((x * std::cos(ang) + y * std::sin(ang)) / fibrePeriod +
                  7.0 * valueNoise3(x, y, zPx, 80 / mpp, seed + 8) + 2.0 * valueNoise3(x, y, zPx, 25 / mpp, seed + 9));
      }
  });
}

float TissueField::maxSdfIn(float x0, float y0, float x1, float y1) const {
  const int i0 = std::max(0, int(std::floor((x0 - m_x0) * m_inv))),
            i1 = std::min(m_nx - 1, int(std::ceil((x1 - m_x0) * m_inv)));
  const int j0 = std::max(0, int(std::floor((y0 - m_y0) * m_inv))),
            j1 = std::min(m_ny - 1, int(std::ceil((y1 - m_y0) * m_inv)));
  float best = -1e6f;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) best = std::max(best, m_grid[size_t(j) * m_nx + i].sdf);
  return best;
}

void TissueField::buildNuclei(const TissueBlock& block, double z) {
  const double mpp = block.params().mpp, cell = 12.0 / mpp, layer = 8.0;  // µm layers in z
  const uint64_t seed = block.params().seed * 1000003 + 17;
  m_nx0 = m_x0, m_ny0 = m_y0, m_cellInv = float(1.0 / cell);
  m_ncx = int(std::ceil((m_nx - 1) * kGridStep / cell)) + 1;
  m_ncy = int(std::ceil((m_ny - 1) * kGridStep / cell)) + 1;
  m_nuclei.assign(size_t(m_ncx) * m_ncy, Nucleus{0, 0, 0, 0});
  const int k0 = int(std::floor(z / layer));
  cv::parallel_for_(cv::Range(0, m_ncy), [&](const cv::Range& r) {
    for (int j = r.start; j < r.end; ++j)
      for (int i = 0; i < m_ncx; ++i) {
        const float ccx = float(m_nx0 + (i + 0.5) * cell), ccy = float(m_ny0 + (j + 0.5) * cell);
        const FieldSample f = sample(ccx, ccy);
        if (f.sdf < -cell) continue;
        const float density = 0.3f + 0.65f * f.epi;
        Nucleus best{0, 0, 0, 0};
        for (int k = k0 - 1; k <= k0 + 1; ++k) {
          const uint64_t h = hash3(i, j, k, seed);
          if (unit(h) > density) continue;
          const double r3 = (2.2 + 1.8 * unit(mix64(h + 1))) / mpp * (f.epi > 0.5f ? 1.0 : 0.8);
          const double nz = (k + unit(mix64(h + 2))) * layer, dz = (z - nz) / mpp;
          if (std::fabs(dz) >= r3) continue;
          const double r2 = r3 * r3 - dz * dz;
          if (r2 <= best.r2) continue;
          const double jitter = std::max(0.0, cell * 0.5 - r3);
          best.cx = float(ccx + (unit(mix64(h + 3)) - 0.5) * 2 * jitter);
          best.cy = float(ccy + (unit(mix64(h + 4)) - 0.5) * 2 * jitter);
          best.r2 = float(r2);
          const float kk = unit(mix64(h + 5));
          best.kind = kk < 0.06f ? -1.f : 0.6f + 0.4f * kk;
        }
        m_nuclei[size_t(j) * m_ncx + i] = best;
      }
  });
}

}  // namespace wsi::synth
