#pragma once
// Per-section precomputed fields of the block at the section's depth z, in block coordinates:
// a coarse grid (signed distance to the outline, tone, epithelial fraction, fibre phase) and a
// nucleus grid (one nucleus per cell at most: the one the section cuts widest). Bilinear lookups
// replace all expensive per-pixel work.
#include <vector>

#include "core/synth/Noise.h"
#include "core/synth/TissueBlock.h"

namespace wsi::synth {

struct FieldSample {
  float sdf, tone, epi, phase;
};

struct Nucleus {
  float cx, cy, r2, kind;  // r2 = 0: none; kind < 0: DAB-positive
};

class TissueField {
 public:
  TissueField(const TissueBlock& block, double zUm, uint64_t sectionSeed);

  // Bilinear lookup; outside the grid returns sdf = -1e6.
  inline FieldSample sample(float bx, float by) const {
    const float gx = (bx - m_x0) * m_inv, gy = (by - m_y0) * m_inv;
    if (!(gx >= 0.f && gy >= 0.f && gx < float(m_nx - 1) && gy < float(m_ny - 1))) return {-1e6f, 0, 0, 0};
    const int ix = int(gx), iy = int(gy);
    const float tx = gx - float(ix), ty = gy - float(iy);
    const FieldSample* a = &m_grid[size_t(iy) * m_nx + ix];
    const FieldSample* c = a + m_nx;
    auto lerp2 = [tx, ty](float p, float q, float r, float s) {
      const float top = p + (q - p) * tx;
      return top + ((r + (s - r) * tx) - top) * ty;
    };
    return {lerp2(a[0].sdf, a[1].sdf, c[0].sdf, c[1].sdf), lerp2(a[0].tone, a[1].tone, c[0].tone, c[1].tone),
            lerp2(a[0].epi, a[1].epi, c[0].epi, c[1].epi), lerp2(a[0].phase, a[1].phase, c[0].phase, c[1].phase)};
  }

  // Nucleus strength in [0, 1] at a block point (max over the 2x2 nearest cells); kind in `kindOut`.
  inline float nucleus(float bx, float by, float& kindOut) const {
    const float cx = (bx - m_nx0) * m_cellInv - 0.5f, cy = (by - m_ny0) * m_cellInv - 0.5f;
    if (!(cx >= 0.f && cy >= 0.f && cx < float(m_ncx - 1) && cy < float(m_ncy - 1))) return 0.f;
    const int ix = int(cx), iy = int(cy);
    float best = 0.f;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const Nucleus& n = m_nuclei[size_t(iy + j) * m_ncx + ix + i];
        const float dx = bx - n.cx, dy = by - n.cy, d2 = dx * dx + dy * dy;
        if (d2 < n.r2) {
          const float v = std::min(1.f, (n.r2 - d2) / (0.45f * n.r2));
          if (v > best) best = v, kindOut = n.kind;
        }
      }
    return best;
  }

  // Largest signed distance to the outline over the grid nodes in a block-coordinate box.
  float maxSdfIn(float x0, float y0, float x1, float y1) const;

  const NoiseTable& fine() const { return m_fine; }
  const NoiseTable& medium() const { return m_medium; }
  int fineOffsetX() const { return m_offX; }
  int fineOffsetY() const { return m_offY; }

 private:
  void buildGrid(const TissueBlock& block, double z);
  void buildNuclei(const TissueBlock& block, double z);

  float m_x0 = 0, m_y0 = 0, m_inv = 1;
  int m_nx = 0, m_ny = 0;
  std::vector<FieldSample> m_grid;
  float m_nx0 = 0, m_ny0 = 0, m_cellInv = 1;
  int m_ncx = 0, m_ncy = 0;
  std::vector<Nucleus> m_nuclei;
  NoiseTable m_fine, m_medium;
  int m_offX = 0, m_offY = 0;
};

}  // namespace wsi::synth
