// Placement of the tissue artefacts and the debris of one section (SectionModel members).
#include <cmath>

#include "core/synth/SectionModel.h"

namespace wsi::synth {
namespace {
constexpr double kPi = 3.14159265358979323846;
double uni(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

Artefact shapeArtefact(ArtefactType type, double s, std::mt19937_64& rng) {
  Artefact a;
  a.type = type;
  a.strength = float(uni(rng, 0, 2 * kPi));
  switch (type) {
    case ArtefactType::Tear:
      a.halfLen = float(uni(rng, 0.05, 0.12) * s), a.width = float(uni(rng, 0.006, 0.014) * s);
      a.falloff = 1.5f * a.width, a.curv = float(uni(rng, 0, 0.3) / a.halfLen);
      break;
    case ArtefactType::Fold:
      a.halfLen = float(uni(rng, 0.05, 0.12) * s), a.width = float(uni(rng, 0.008, 0.02) * s);
      a.falloff = 2.f * a.width, a.curv = float(uni(rng, 0, 0.2) / a.halfLen);
      break;
    case ArtefactType::Compression:
      a.halfLen = float(uni(rng, 0.06, 0.12) * s), a.width = float(uni(rng, 0.01, 0.025) * s);
      a.strength = float(uni(rng, 0.4, 0.9));
      break;
    case ArtefactType::Missing:
      a.halfLen = float(uni(rng, 0.02, 0.045) * s), a.width = float(a.halfLen * uni(rng, 0.6, 1.0));
      break;
  }
  return a;
}

// Distance from the vessel's centre line (in the section) at which an artefact of this shape starts.
double clearance(const Artefact& a) {
  switch (a.type) {
    case ArtefactType::Tear: return 0.7 * a.width + 6;
    case ArtefactType::Fold: return 6;
    case ArtefactType::Compression: return 0.6 * a.width;
    case ArtefactType::Missing: return 1.3 * a.width + 6;
  }
  return 0;
}
}  // namespace

void SectionModel::makeArtefacts(std::mt19937_64& rng) {
  const SynthParams& p = m_block->params();
  const double s = m_block->side();
  const int count = std::uniform_int_distribution<int>(p.artefactsMin, p.artefactsMax)(rng);
  std::vector<cv::Point2d> centres;  // lumen centres in the section (rigid)
  for (const VesselSlice& v : m_vessels) centres.push_back(rigidToSection(v.cx, v.cy));
  for (int k = 0; k < count; ++k) {
    const auto type = static_cast<ArtefactType>(std::uniform_int_distribution<int>(0, 3)(rng));
    const bool near = !m_vessels.empty() && (k + m_index) % 2 == 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
      Artefact a = shapeArtefact(type, s, rng);
      const double dir = uni(rng, 0, 2 * kPi);
      cv::Point2d o;
      if (near) {
        const int vi = std::uniform_int_distribution<int>(0, int(m_vessels.size()) - 1)(rng);
        const double d = m_vessels[vi].outer() + clearance(a);
        o = centres[vi] + cv::Point2d(std::cos(dir), std::sin(dir)) * d;
        a.ux = float(std::sin(dir)), a.uy = float(-std::cos(dir));  // normal points away from the vessel
        a.nearVessel = m_block->tubes()[m_vessels[vi].tube].id;
      } else {
        const cv::Point2d b = randomTissuePoint(rng, 0.8);
        o = rigidToSection(b.x, b.y);
        a.ux = float(std::cos(dir)), a.uy = float(std::sin(dir));
        bool far = true;
        for (size_t i = 0; i < centres.size(); ++i)
          far = far && cv::norm(o - centres[i]) > m_vessels[i].outer() + 0.04 * s + 0.6 * a.halfLen;
        if (!far) continue;
      }
      a.ox = float(o.x), a.oy = float(o.y);
      if (a.type == ArtefactType::Missing) a.curv = 0;
      computeBoxes(a);
      bool spares = true;  // no gap or hole may touch a lumen or its wall
      for (const VesselSlice& v : m_vessels)
        for (int i = 0; i <= 48 && spares; ++i) {
          const double ang = i * kPi / 24, rr = i == 48 ? 0 : v.outer();
          const cv::Point2d q = rigidToSection(v.cx + rr * std::cos(ang), v.cy + rr * std::sin(ang));
          MapState st;
          float x = float(q.x), y = float(q.y);
          applyInverse(a, x, y, st);
          spares = !st.white;
        }
      if (!spares) continue;
      m_artefacts.push_back(a);
      m_maxDisplacement = std::max(m_maxDisplacement, m_maxDisplacement + a.width);
      break;
    }
  }
}

void SectionModel::makeDebris(std::mt19937_64& rng) {
  const SynthParams& p = m_block->params();
  const double s = m_block->side(), um = 1.0 / p.mpp;
  for (int k = 0; k < p.debrisPerSection; ++k) {
    Debris d;
    for (int attempt = 0; attempt < 60; ++attempt) {
      const bool border = k % 3 == 0;
      double x = uni(rng, 0, p.width), y = uni(rng, 0, p.height);
      if (border) {
        const double e = uni(rng, 0.005, 0.04) * s;
        switch (k % 4) {
          case 0: x = e; break;
          case 1: y = e; break;
          case 2: x = p.width - e; break;
          default: y = p.height - e; break;
        }
      }
      const Eigen::Vector2d b = apply(m_blockToSection.inverse(), Eigen::Vector2d(x, y));
      if (!insideTissue(b.x(), b.y(), -0.02 * s)) {
        d.cx = float(x), d.cy = float(y);
        break;
      }
    }
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    const double size = kind == 3 ? uni(rng, 80, 220) * um : uni(rng, 6, 40) * um;
    d.rx = float(size), d.ry = float(size * (kind == 4 ? uni(rng, 0.01, 0.03) : uni(rng, 0.4, 1.0)));
    if (kind == 4) d.rx *= 4;
    d.angle = float(uni(rng, 0, kPi));
    d.cosA = std::cos(d.angle), d.sinA = std::sin(d.angle);
    const double c = kind == 3 ? uni(rng, 0.03, 0.1) : uni(rng, 0.4, 1.1);
    d.od[kind == 4                ? 0
         : std::min(kind, 3) == 3 ? int(uni(rng, 0, 3.99))
                                  : (kind == 0   ? 0
                                     : kind == 1 ? 2
                                                 : 3)] = float(c);
    d.od[1] = float(0.1 * c);
    d.edge = float(kind == 3 ? size * 0.3 : 1.5);
    const float r = std::max(d.rx, d.ry) + 2;
    d.bbox = cv::Rect(int(d.cx - r), int(d.cy - r), int(2 * r) + 2, int(2 * r) + 2);
    m_debris.push_back(d);
  }
}

}  // namespace wsi::synth
