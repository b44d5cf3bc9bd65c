#include "core/synth/StainProtocol.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wsi::synth {
namespace {

// Every protocol starts from the defaults ("combined") and sets what differs.
StainProtocol he() {
  StainProtocol p;
  p.name = "he";
  // Macenko et al.'s reference H&E vectors, measured on real slides: Ruifrok's eosin absorbs too
  // little blue, which turns H&E magenta.
  const float h[3] = {0.5626f, 0.7201f, 0.4062f}, e[3] = {0.2159f, 0.8012f, 0.5581f};
  std::copy(h, h + 3, p.hematoxylinOd), std::copy(e, e + 3, p.eosinOd);
  p.tissueHem = 1.6f, p.nucleusHem = 1.45f, p.cytoEosin = 2.4f, p.fibreEosin = 0.3f;
  p.neutral = 0.3f, p.fibreNeutral = 0.01f;
  p.cellDab = 0, p.cellHem = 0;                           // the CD31+ cells are ordinary nuclei in H&E
  p.wallDab = 0, p.wallHem = 0.06f, p.wallEosin = 0.22f;  // vessel walls are eosinophilic
  p.smaRed = 0, p.smaEosin = 0.32f;                       // smooth muscle most of all
  p.lumenHem = 0.5f, p.lumenEosin = 0.6f, p.lumenNeutral = 0.006f;
  p.plasma = {0.012f, 0.11f, 0, 0, 0.015f, 0};  // pale eosinophilic
  p.redCell = {0, 0.5f, 0, 0, 0.01f, 0.2f};     // bright orange-red
  p.leukocyte = {0.75f, 0.06f, 0, 0, 0.02f, 0};
  return p;
}

// IHC: hematoxylin counterstain (lighter than in H&E), no eosin, faint non-specific DAB; the lumen's
// plasma greyish, red cells their own orange-brown (endogenous peroxidase blocked, haemoglobin unstained).
StainProtocol ihcBase(const char* name) {
  StainProtocol p;
  p.name = name;
  p.ihc = true;
  p.tissueHem = 0.7f, p.nucleusHem = 0.6f, p.cytoEosin = 0, p.fibreEosin = 0;
  p.neutral = 0.8f, p.fibreNeutral = 0.025f;
  p.cellDab = 0, p.cellHem = 0;
  p.wallDab = 0, p.wallHem = 0.04f, p.smaRed = 0;
  p.backgroundDab = 0.035f;
  p.lumenHem = 0.5f, p.lumenEosin = 0, p.lumenNeutral = 0.008f;
  p.plasma = {0.012f, 0, 0.01f, 0, 0.03f, 0};
  p.redCell = {0, 0, 0, 0, 0.01f, 0.42f};
  p.leukocyte = {0.4f, 0, 0, 0, 0.02f, 0};
  return p;
}

StainProtocol cd31Sma() {  // double stain: CD31 (DAB) endothelium and wall, SMA (fast red) media
  StainProtocol p = ihcBase("cd31-sma");
  p.cellDab = 0.55f, p.cellHem = 0.1f;
  p.wallDab = 0.5f, p.wallDabFade = 0.6f, p.smaRed = 0.45f;  // CD31 strongest on the endothelium
  return p;
}

StainProtocol cd31() {
  StainProtocol p = ihcBase("cd31");
  p.cellDab = 0.55f, p.cellHem = 0.1f;
  p.wallDab = 0.5f, p.wallDabFade = 0.6f;
  return p;
}

StainProtocol nuclear() {  // hematoxylin alone: nuclei, a faint blue tissue, nothing else
  StainProtocol p = ihcBase("nuclear");
  p.tissueHem = 1.1f, p.nucleusHem = 1.1f, p.neutral = 0.6f, p.wallHem = 0.06f;
  p.backgroundDab = 0;
  p.plasma = {0.016f, 0, 0, 0, 0.025f, 0};
  p.leukocyte = {0.65f, 0, 0, 0, 0.02f, 0};
  return p;
}

StainProtocol ki67() {  // DAB on a fraction of the nuclei (proliferating cells)
  StainProtocol p = ihcBase("ki67");
  p.ki67Fraction = 0.15f, p.ki67Dab = 0.7f;
  p.wallHem = 0.05f;
  return p;
}

const std::array<StainProtocol, 6>& table() {
  static const std::array<StainProtocol, 6> t = {StainProtocol{}, he(), cd31Sma(), cd31(), nuclear(), ki67()};
  return t;
}

void normalise(float* v) {
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; ++c) v[c] /= n;
}

}  // namespace

const StainProtocol* findStainProtocol(const std::string& name) {
  for (const StainProtocol& p : table())
    if (name == p.name) return &p;
  return nullptr;
}

std::vector<std::string> stainProtocolNames() {
  std::vector<std::string> names;
  for (const StainProtocol& p : table()) names.emplace_back(p.name);
  return names;
}

StainVectors baseStainVectors(const StainProtocol& protocol) {
  StainVectors s{{{0, 0, 0}, {0, 0, 0}, {0.268f, 0.570f, 0.776f}, {0.214f, 0.851f, 0.478f}, {0.11f, 0.42f, 0.90f}}};
  for (int c = 0; c < 3; ++c) s.v[0][c] = protocol.hematoxylinOd[c], s.v[1][c] = protocol.eosinOd[c];
  normalise(s.v[4]);
  return s;
}

StainVectors perturbStainVectors(const StainVectors& base, double maxDeg, std::mt19937_64& rng) {
  if (maxDeg <= 0) return base;
  std::uniform_real_distribution<double> uni(-1, 1);
  StainVectors out = base;
  for (auto& v : out.v) {
    // Turning v about an axis a ⟂ v by θ moves it to v cos θ + w sin θ with w = a × v, a unit vector
    // ⟂ v: draw w directly (a random direction made perpendicular to v). Draws that would make a
    // component negative (no stain absorbs negatively) are drawn again, so the angle stays exact.
    for (int attempt = 0; attempt < 100; ++attempt) {
      double w[3];
      for (double& x : w) x = uni(rng);
      const double along = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
      for (int c = 0; c < 3; ++c) w[c] -= along * v[c];
      const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      const double theta = uni(rng) * maxDeg * 3.14159265358979323846 / 180;
      if (n < 1e-3) continue;
      float t[3];
      for (int c = 0; c < 3; ++c) t[c] = float(v[c] * std::cos(theta) + w[c] / n * std::sin(theta));
      if (std::min({t[0], t[1], t[2]}) < 0.005f) continue;
      std::copy(t, t + 3, v);
      normalise(v);
      break;
    }
  }
  return out;
}

}  // namespace wsi::synth
