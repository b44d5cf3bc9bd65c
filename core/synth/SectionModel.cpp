#include "core/synth/SectionModel.h"

#include <cmath>

#include "core/common/Error.h"

namespace wsi::synth {
namespace {
constexpr double kPi = 3.14159265358979323846;
double uni(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
}  // namespace

SectionModel::SectionModel(const TissueBlock& block, int index)
    : m_block(&block), m_index(index), m_z(block.sectionZ(index)),
      m_seed(mix64(block.params().seed * 0x9E3779B97F4A7C15ULL + uint64_t(index) * 7919 + 5)) {
  std::mt19937_64 rng(m_seed);
  makeStain(rng);
  makeVessels();
  m_field = std::make_unique<TissueField>(block, m_z, m_seed);
  makeRigid(rng);
  makeWarp(rng);
  makeArtefacts(rng);
  makeDebris(rng);
}

// Amounts from the section's main random stream (as the first generator drew them); the protocol, the
// hues and the red-cell lattice from a stream of their own, so a stack's geometry is the same whatever
// its stains.
void SectionModel::makeStain(std::mt19937_64& rng) {
  const SynthParams& p = m_block->params();
  auto vary = [&](double lo) { return float(std::max(lo, 1.0 + p.stainVariation * uni(rng, -1, 1))); };
  m_stain.hematoxylin = vary(0.3), m_stain.eosin = vary(0.3), m_stain.dab = vary(0.3), m_stain.red = vary(0.3);
  m_stain.background = float(uni(rng, 0.01, 0.03));
  const std::string name = p.stains.empty() ? "combined" : p.stains[size_t(m_index) % p.stains.size()];
  m_protocol = findStainProtocol(name);
  if (!m_protocol) throw UsageError("synth", "unknown stain protocol '" + name + "'");
  std::mt19937_64 hue(mix64(m_seed ^ 0x5374e1a5c0ffee11ULL));
  m_stain.vectors = perturbStainVectors(baseStainVectors(*m_protocol), p.stainHueDeg, hue);
  m_cells.cell = float(7.5 / p.mpp), m_cells.cellInv = 1.f / m_cells.cell;
  m_cells.rMin = float(3.2 / p.mpp), m_cells.rMax = float(3.75 / p.mpp);
  m_cells.seed = mix64(p.seed * 0x2545F4914F6CDD1DULL + 41);
  m_cells.layer = m_index;
}

void SectionModel::makeVessels() {
  const SynthParams& p = m_block->params();
  for (size_t t = 0; t < m_block->tubes().size(); ++t) {
    const VesselTube& tube = m_block->tubes()[t];
    if (!tube.existsAt(m_z)) continue;
    VesselSlice v;
    v.tube = int(t);
    const Eigen::Vector2d c = tube.centre(m_z), g = tube.slope(m_z);
    v.cx = float(c.x()), v.cy = float(c.y());
    const double gn = g.norm();
    if (gn > 1e-9) v.dx = float(g.x() / gn), v.dy = float(g.y() / gn);
    v.cosTilt = float(1.0 / std::sqrt(1.0 + gn * gn));
    v.r = float(tube.radius(m_z)), v.wall = float(v.r * tube.wallFrac), v.sma = float(v.r * tube.smaFrac);
    v.rag = float(p.wallRaggedness);
    if (tube.contentFill > 0) {
      ContentSlice& k = v.content;
      const double wave = std::sin(tube.contentW * m_z + tube.contentPhase);
      const double fill = tube.contentFill * (1 + tube.contentFillAmp * wave);
      k.fill = float(std::clamp(fill, 0.1, 1.0));
      const double off = (1 - k.fill) * tube.contentShift, a = tube.contentAngle + tube.contentTurn * m_z;
      k.ox = float(off * std::cos(a)), k.oy = float(off * std::sin(a));
      k.rim = float(tube.contentRim), k.cellDensity = float(p.redCellDensity);
    }
    m_vessels.push_back(v);
  }
}

void SectionModel::makeRigid(std::mt19937_64& rng) {
  const SynthParams& p = m_block->params();
  const TissueOutline& o = m_block->outline();
  const double s = m_block->side(), margin = 0.015 * s + p.warpAmplitude * s / 4096;
  for (int attempt = 0; attempt < 300; ++attempt) {
    const double maxRad = p.maxRotationDeg * kPi / 180;
    const double theta = !p.rotate ? 0.0 : p.maxRotationDeg >= 180 ? uni(rng, 0, 2 * kPi) : uni(rng, -maxRad, maxRad);
    const double shrink = attempt < 200 ? 1.0 : 0.0;
    const double tx = shrink * uni(rng, -1, 1) * p.maxTranslationFraction * s;
    const double ty = shrink * uni(rng, -1, 1) * p.maxTranslationFraction * s;
    const Transform t = rigidAbout(theta, o.cx, o.cy, tx, ty);
    bool ok = true;
    for (int i = 0; i < 360 && ok; ++i) {
      const double a = i * kPi / 180, r = o.radius(a, m_z) + 24.0 / p.mpp * 0.5;
      const Eigen::Vector2d q = apply(t, Eigen::Vector2d(o.cx + r * std::cos(a), o.cy + r * std::sin(a)));
      ok = q.x() > margin && q.y() > margin && q.x() < p.width - margin && q.y() < p.height - margin;
    }
    if (ok || attempt == 299) {
      m_blockToSection = t;
      break;
    }
  }
  const Transform inv = m_blockToSection.inverse();
  for (int i = 0; i < 6; ++i) m_s2b[i] = float(inv(i / 3, i % 3));
}

void SectionModel::makeWarp(std::mt19937_64& rng) {
  const SynthParams& p = m_block->params();
  const double s = m_block->side(), amp = p.warpAmplitude * s / 4096, step = 64;
  m_warpN = int(std::ceil(std::max(p.width, p.height) / step)) + 2;
  m_warpInv = float(1.0 / step);
  m_warp.assign(size_t(m_warpN) * m_warpN, cv::Vec2f(0, 0));
  struct Wave {
    double kx, ky, phase, ax, ay;
  };
  std::vector<Wave> waves;
  for (int k = 0; k < 3; ++k) {
    const double lambda = s * uni(rng, 0.25, 0.8), dir = uni(rng, 0, 2 * kPi), w = amp / 3 * uni(rng, 0.6, 1.4);
    waves.push_back({2 * kPi / lambda * std::cos(dir), 2 * kPi / lambda * std::sin(dir), uni(rng, 0, 2 * kPi),
                     w * std::cos(uni(rng, 0, 2 * kPi)), w * std::sin(uni(rng, 0, 2 * kPi))});
  }
  for (int j = 0; j < m_warpN; ++j)
    for (int i = 0; i < m_warpN; ++i) {
      double dx = 0, dy = 0;
      for (const Wave& w : waves) {
        const double v = std::sin(w.kx * i * step + w.ky * j * step + w.phase);
        dx += w.ax * v, dy += w.ay * v;
      }
      m_warp[size_t(j) * m_warpN + i] = cv::Vec2f(float(dx), float(dy));
    }
  m_maxDisplacement = float(amp * 1.5);
}

void SectionModel::toBlock(float sx, float sy, float& bx, float& by, MapState& st) const {
  std::vector<const Artefact*> all;
  for (const Artefact& a : m_artefacts) all.push_back(&a);
  toBlock(sx, sy, bx, by, st, all.data(), int(all.size()));
}

cv::Point2d SectionModel::rigidToSection(double bx, double by) const {
  const Eigen::Vector2d q = apply(m_blockToSection, Eigen::Vector2d(bx, by));
  return {q.x(), q.y()};
}

cv::Point2d SectionModel::toSection(double bx, double by) const {
  cv::Point2d p = rigidToSection(bx, by);
  const Eigen::Matrix2d r = m_blockToSection.topLeftCorner<2, 2>();
  for (int it = 0; it < 60; ++it) {
    float qx, qy;
    MapState st;
    toBlock(float(p.x), float(p.y), qx, qy, st);
    const Eigen::Vector2d d = r * Eigen::Vector2d(bx - qx, by - qy);
    p.x += 0.8 * d.x(), p.y += 0.8 * d.y();
    if (d.norm() < 1e-3) break;
  }
  return p;
}

bool SectionModel::insideTissue(double bx, double by, double margin) const {
  const TissueOutline& o = m_block->outline();
  const double dx = bx - o.cx, dy = by - o.cy;
  return std::hypot(dx, dy) + margin < o.radius(std::atan2(dy, dx), m_z);
}

cv::Point2d SectionModel::randomTissuePoint(std::mt19937_64& rng, double maxRel) const {
  const TissueOutline& o = m_block->outline();
  const double a = uni(rng, 0, 2 * kPi), r = o.radius(a, m_z) * maxRel * std::sqrt(uni(rng, 0, 1));
  return {o.cx + r * std::cos(a), o.cy + r * std::sin(a)};
}

}  // namespace wsi::synth
