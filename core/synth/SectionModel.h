#pragma once
// Everything that makes one section: its depth, rigid motion, smooth warp, artefacts, debris,
// stain and the block fields at its depth. Built deterministically from (params, index).
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "core/common/Transform.h"
#include "core/synth/Artefacts.h"
#include "core/synth/LumenContent.h"
#include "core/synth/StainProtocol.h"
#include "core/synth/TissueField.h"

namespace wsi::synth {

struct StainScale {
  float hematoxylin = 1, eosin = 1, dab = 1, red = 1, background = 0.02f;
  StainVectors vectors = baseStainVectors();  // this slide's hue of each stain (set by the protocol)
};

// A vessel tube's cross-section at the section's depth, in block coordinates.
struct VesselSlice {
  int tube = -1;
  float cx = 0, cy = 0;            // lumen centre
  float dx = 1, dy = 0;            // direction of the tilt (unit)
  float cosTilt = 1;               // along-tilt axis is stretched by 1/cosTilt
  float r = 0, wall = 0, sma = 0;  // lumen radius and ring thicknesses (px)
  float rag = 0;                   // roughness of the lumen's edge (fraction of r)
  ContentSlice content;            // what the lumen holds here
  float outer() const { return (r * (1 + rag) + wall + sma) / cosTilt * 1.1f + 4; }
};

class SectionModel {
 public:
  SectionModel(const TissueBlock& block, int index);

  int index() const { return m_index; }
  double z() const { return m_z; }
  const TissueBlock& block() const { return *m_block; }
  const Transform& blockToSection() const { return m_blockToSection; }
  const TissueField& field() const { return *m_field; }
  const std::vector<Artefact>& artefacts() const { return m_artefacts; }
  const std::vector<Debris>& debris() const { return m_debris; }
  const std::vector<VesselSlice>& vessels() const { return m_vessels; }
  const StainScale& stain() const { return m_stain; }
  const StainProtocol& protocol() const { return *m_protocol; }
  const CellLattice& cellLattice() const { return m_cells; }
  float maxDisplacement() const { return m_maxDisplacement; }

  // Section px -> block px through warp, artefacts and the inverse rigid motion. `list` holds the
  // artefacts to apply (all of them, or those whose influence meets the tile being rendered);
  // (st.x2, st.y2) becomes the block point of a fold's second layer.
  inline void toBlock(float sx, float sy, float& bx, float& by, MapState& st, const Artefact* const* list,
                      int n) const {
    float wx, wy;
    warp(sx, sy, wx, wy);
    float x = sx - wx, y = sy - wy;
    for (int i = 0; i < n; ++i) applyInverse(*list[i], x, y, st);
    bx = m_s2b[0] * x + m_s2b[1] * y + m_s2b[2];
    by = m_s2b[3] * x + m_s2b[4] * y + m_s2b[5];
    if (st.doubled) {
      const float x2 = st.x2, y2 = st.y2;
      st.x2 = m_s2b[0] * x2 + m_s2b[1] * y2 + m_s2b[2];
      st.y2 = m_s2b[3] * x2 + m_s2b[4] * y2 + m_s2b[5];
    }
  }
  void toBlock(float sx, float sy, float& bx, float& by, MapState& st) const;
  // Inverse of toBlock by fixed-point iteration (valid away from gaps): block px -> section px.
  cv::Point2d toSection(double bx, double by) const;
  // Rigid part only (no warp, no artefacts).
  cv::Point2d rigidToSection(double bx, double by) const;
  // Whether block point (bx, by) lies inside the tissue outline at this depth, `margin` px in.
  bool insideTissue(double bx, double by, double margin) const;

 private:
  void makeStain(std::mt19937_64& rng);
  void makeVessels();
  void makeRigid(std::mt19937_64& rng);
  void makeWarp(std::mt19937_64& rng);
  void makeArtefacts(std::mt19937_64& rng);
  void makeDebris(std::mt19937_64& rng);
  cv::Point2d randomTissuePoint(std::mt19937_64& rng, double maxRel) const;
  inline void warp(float sx, float sy, float& wx, float& wy) const {
    const float gx = std::clamp(sx * m_warpInv, 0.f, float(m_warpN - 1) - 1e-3f);
    const float gy = std::clamp(sy * m_warpInv, 0.f, float(m_warpN - 1) - 1e-3f);
    const int ix = int(gx), iy = int(gy);
    const float tx = gx - ix, ty = gy - iy;
    const cv::Vec2f* a = &m_warp[size_t(iy) * m_warpN + ix];
    const cv::Vec2f* c = a + m_warpN;
    const cv::Vec2f top = a[0] + (a[1] - a[0]) * tx, bottom = c[0] + (c[1] - c[0]) * tx;
    const cv::Vec2f v = top + (bottom - top) * ty;
    wx = v[0], wy = v[1];
  }

  const TissueBlock* m_block;
  int m_index;
  double m_z;
  uint64_t m_seed;
  Transform m_blockToSection = Transform::Identity();
  float m_s2b[6] = {1, 0, 0, 0, 1, 0};
  std::vector<cv::Vec2f> m_warp;
  int m_warpN = 0;
  float m_warpInv = 1;
  float m_maxDisplacement = 0;
  std::vector<Artefact> m_artefacts;
  std::vector<Debris> m_debris;
  std::vector<VesselSlice> m_vessels;
  StainScale m_stain;
  const StainProtocol* m_protocol = nullptr;
  CellLattice m_cells;
  std::unique_ptr<TissueField> m_field;
};

}  // namespace wsi::synth
