#pragma once
// The paper's section artefacts as inverse maps (section px -> pre-artefact px) plus debris.
// Each artefact lives in a local frame: origin o, unit tangent u, normal n; the curve is
// s = dot(p - o, n) - curv * along², along = dot(p - o, u), tapering to nothing at |along| = halfLen.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wsi::synth {

enum class ArtefactType { Tear, Fold, Compression, Missing };
const char* artefactName(ArtefactType t);

struct Artefact {
  ArtefactType type = ArtefactType::Tear;
  float ox = 0, oy = 0, ux = 1, uy = 0;  // n = (-uy, ux)
  float halfLen = 1, width = 1, curv = 0, falloff = 1, strength = 0;
  cv::Rect bbox;       // where it is visible (ground truth), section level-0 px
  cv::Rect influence;  // where the mapping differs from identity (culling)
  std::string nearVessel;
};

// Per-pixel state of the inverse mapping.
struct MapState {
  bool white = false;    // a gap or missing tissue: glass
  bool doubled = false;  // a fold: a second tissue layer at (x2, y2)
  float x2 = 0, y2 = 0;
  float density = 1.0f;  // > 1 where compressed
};

// Applies the inverse map of `a` to (x, y) (and to the second layer if any).
void applyInverse(const Artefact& a, float& x, float& y, MapState& st);

// Computes bbox and influence from the geometry; `margin` = extra px of influence.
void computeBoxes(Artefact& a);

struct Debris {
  float cx = 0, cy = 0, rx = 1, ry = 1, angle = 0, cosA = 1, sinA = 0;
  float od[4] = {0, 0, 0, 0};  // hematoxylin, eosin, DAB, red concentrations
  float edge = 1;              // soft edge width (px)
  cv::Rect bbox;
};

}  // namespace wsi::synth
