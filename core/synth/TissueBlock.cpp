#include "core/synth/TissueBlock.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/synth/Noise.h"

namespace wsi::synth {
namespace {
constexpr double kPi = 3.14159265358979323846;
double uniform(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
}  // namespace

double TissueOutline::radius(double theta, double zUm) const {
  double f = 1.0;
  for (size_t k = 0; k < amp.size(); ++k) f += amp[k] * std::cos((k + 2) * theta + phase[k] + zDrift * zUm * (k + 1));
  return r0 * f;
}

double TissueOutline::maxRadius() const {
  double m = 0;
  for (int i = 0; i < 720; ++i) m = std::max(m, radius(i * kPi / 360, 0));
  return m;
}

double TissueOutline::minRadius() const {
  double m = 1e300;
  for (int i = 0; i < 720; ++i) m = std::min(m, radius(i * kPi / 360, 0));
  return m;
}

Eigen::Vector2d VesselTube::centre(double zUm) const {
  const double dz = zUm - z0;
  return p0 + g * (dz / mpp) + Eigen::Vector2d(a.x() * std::sin(w * dz + phi.x()), a.y() * std::sin(w * dz + phi.y()));
}

Eigen::Vector2d VesselTube::slope(double zUm) const {
  const double dz = zUm - z0;
  const Eigen::Vector2d da(a.x() * w * std::cos(w * dz + phi.x()), a.y() * w * std::cos(w * dz + phi.y()));
  return g + da * mpp;  // (px per µm) * (µm per px)
}

double VesselTube::radius(double zUm) const { return r0 * (1.0 + rAmp * std::sin(rW * (zUm - z0) + rPhi)); }

double TissueBlock::side() const { return std::min(m_params.width, m_params.height); }

TissueBlock::TissueBlock(const SynthParams& params) : m_params(params) {
  std::mt19937_64 rng(mix64(params.seed * 0x100000001b3ULL + 11));
  m_outline.cx = params.width * 0.5;
  m_outline.cy = params.height * 0.5;
  for (size_t k = 0; k < m_outline.amp.size(); ++k) {
    m_outline.amp[k] = uniform(rng, 0.02, 0.11) / std::sqrt(double(k + 1));
    m_outline.phase[k] = uniform(rng, 0, 2 * kPi);
  }
  m_outline.zDrift = uniform(rng, -1e-3, 1e-3);
  m_outline.r0 = 1.0;
  m_outline.r0 = params.tissueFraction * side() * 0.5 / m_outline.maxRadius();
  makeTubes();
  fillLumens();
}

void TissueBlock::fillLumens() {
  const int n = int(m_tubes.size()), count = int(std::lround(m_params.lumenContent * n));
  if (count == 0) return;
  std::mt19937_64 rng(mix64(m_params.seed * 0x100000001b3ULL + 37));
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (int k = 0; k < count; ++k) {
    VesselTube& t = m_tubes[order[k]];
    t.contentFill = std::clamp(m_params.lumenContentFill * uniform(rng, 0.75, 1.25), 0.1, 1.0);
    t.contentFillAmp = uniform(rng, 0.05, 0.2);
    t.contentW = 2 * kPi / uniform(rng, 40, 120);  // per µm
    t.contentPhase = uniform(rng, 0, 2 * kPi);
    t.contentAngle = uniform(rng, 0, 2 * kPi);
    t.contentTurn = uniform(rng, -0.01, 0.01);  // rad per µm
    t.contentShift = uniform(rng, 0.3, 0.95);   // how far off-centre a partial mass sits
    t.contentRim = uniform(rng, 0.04, 0.14);
  }
}

void TissueBlock::makeTubes() {
  std::mt19937_64 rng(mix64(m_params.seed * 0x100000001b3ULL + 23));
  const double s = side(), depth = std::max(1, m_params.sections - 1) * m_params.sectionThicknessUm;
  const double placeR = 0.62 * m_outline.minRadius();
  for (int v = 0; v < m_params.vessels; ++v) {
    VesselTube t;
    t.id = "v" + std::to_string(v + 1);
    t.mpp = m_params.mpp;
    t.r0 = s * uniform(rng, m_params.lumenRadiusMin, m_params.lumenRadiusMax);
    // Keep vessels apart (4 x the sum of the radii) and well inside the tissue. When no draw is
    // both (large lumens in a small section), the draw farthest from the others (in sums of radii)
    // is kept, not the last one, which could lie on another vessel and merge the two lumens. (Every
    // draw lies within 0.62 of the tissue's radius, as the last one did.)
    double best = -1;
    Eigen::Vector2d bestP0 = {m_outline.cx, m_outline.cy};
    for (int attempt = 0; attempt < 400; ++attempt) {
      const double rr = placeR * std::sqrt(uniform(rng, 0, 1)), aa = uniform(rng, 0, 2 * kPi);
      const Eigen::Vector2d p0 = {m_outline.cx + rr * std::cos(aa), m_outline.cy + rr * std::sin(aa)};
      double apart = std::numeric_limits<double>::infinity();  // distance to the nearest, in sums of radii
      for (const auto& o : m_tubes) apart = std::min(apart, (o.p0 - p0).norm() / (o.r0 + t.r0));
      if (rr + 3 * t.r0 < placeR * 1.3 && apart > 4.0) {
        bestP0 = p0;
        break;
      }
      if (apart > best) best = apart, bestP0 = p0;
    }
    t.p0 = bestP0;
    const double tilt = uniform(rng, 0.15, 1.0) * m_params.maxTiltDeg * kPi / 180, az = uniform(rng, 0, 2 * kPi);
    t.g = std::tan(tilt) * Eigen::Vector2d(std::cos(az), std::sin(az));
    t.w = 2 * kPi / uniform(rng, 150, 400);
    t.a = Eigen::Vector2d(uniform(rng, -1, 1), uniform(rng, -1, 1)) * (0.15 / t.w / m_params.mpp);
    t.phi = {uniform(rng, 0, 2 * kPi), uniform(rng, 0, 2 * kPi)};
    t.rAmp = uniform(rng, 0.04, 0.12);
    t.rW = 2 * kPi / uniform(rng, 60, 200);
    t.rPhi = uniform(rng, 0, 2 * kPi);
    t.wallFrac = uniform(rng, 0.18, 0.3);
    t.smaFrac = (v % 2 == 0) ? uniform(rng, 0.35, 0.6) : 0.0;
    t.z0 = 0;
    m_tubes.push_back(t);
  }
  if (m_params.branch && !m_tubes.empty()) {  // a branch leaving v1 (by default shortly before the first section)
    const VesselTube& p = m_tubes.front();
    VesselTube b = p;
    b.id = "v" + std::to_string(m_tubes.size() + 1);
    b.parent = 0;
    b.z0 = m_params.branchStart * depth - (m_params.branchStart < 0 ? 2 * m_params.sectionThicknessUm : 0);
    b.p0 = p.centre(b.z0);
    b.r0 = p.r0 * uniform(rng, 0.5, 0.7);
    const double needed = (p.r0 + b.r0) * 0.9 / ((depth - b.z0) / m_params.mpp);  // separate by the last section
    const double az = uniform(rng, 0, 2 * kPi);
    b.g = p.slope(b.z0) + std::max(needed, 0.5) * Eigen::Vector2d(std::cos(az), std::sin(az));
    if (b.g.norm() > 1.43) b.g *= 1.43 / b.g.norm();
    b.a.setZero();
    b.smaFrac = 0;
    m_tubes.push_back(b);
  }
}

}  // namespace wsi::synth
