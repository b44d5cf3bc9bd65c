#include "core/synth/Artefacts.h"

#include <algorithm>
#include <cmath>

namespace wsi::synth {

const char* artefactName(ArtefactType t) {
  switch (t) {
    case ArtefactType::Tear: return "tear";
    case ArtefactType::Fold: return "fold";
    case ArtefactType::Compression: return "compression";
    case ArtefactType::Missing: return "missing";
  }
  return "?";
}

namespace {
inline float taper(float along, float halfLen) {
  const float t = along / halfLen;
  if (t <= -1.f || t >= 1.f) return 0.f;
  const float q = 1.f - t * t;
  return q * q;
}
// Ragged edges: a cheap 1D pseudo-noise along the curve, in [0.75, 1.25].
inline float ragged(float along, float strength) {
  return 1.f + 0.25f * std::sin(along * 0.11f + strength) * std::sin(along * 0.037f + 2.f * strength);
}
}  // namespace

void applyInverse(const Artefact& a, float& x, float& y, MapState& st) {
  const float nx = -a.uy, ny = a.ux;
  const float dx = x - a.ox, dy = y - a.oy;
  const float along = dx * a.ux + dy * a.uy;
  const float s = dx * nx + dy * ny - a.curv * along * along;
  const float tp = taper(along, a.halfLen);
  if (a.type == ArtefactType::Missing) {
    const float q = (along / a.halfLen) * (along / a.halfLen) + (s / a.width) * (s / a.width);
    if (q < ragged(along * 3.f + s * 2.f, a.strength)) st.white = true;
    return;
  }
  if (tp <= 0.f) return;
  if (a.type == ArtefactType::Tear) {
    const float g = a.width * tp * ragged(along, a.strength);
    const float as = std::fabs(s);
    if (as < 0.5f * g) {
      st.white = true;
      return;
    }
    const float shift = -std::copysign(0.5f * g * std::exp(-(as - 0.5f * g) / a.falloff), s);
    x += nx * shift;
    y += ny * shift;
  } else if (a.type == ArtefactType::Fold) {
    const float w = a.width * tp;
    if (s >= 0.f && s < w) {
      st.doubled = true;
      st.x2 = x + nx * w;
      st.y2 = y + ny * w;
    } else if (s >= w) {
      const float shift = w * std::exp(-(s - w) / a.falloff);
      x += nx * shift;
      y += ny * shift;
    }
  } else {  // compression: t = s (1 + c e^{-s²/σ²})
    const float e = std::exp(-(s * s) / (a.width * a.width));
    const float c = a.strength * tp;
    x += nx * (s * c * e);
    y += ny * (s * c * e);
    st.density *= 1.f + c * e * (1.f - 2.f * s * s / (a.width * a.width));
  }
}

namespace {
cv::Rect boxOf(const Artefact& a, float sLo, float sHi, float alongMax) {
  const float nx = -a.uy, ny = a.ux;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int i = 0; i <= 16; ++i) {
    const float al = -alongMax + 2.f * alongMax * float(i) / 16.f;
    for (float s : {sLo, sHi}) {
      const float ss = s + a.curv * al * al;
      const float px = a.ox + a.ux * al + nx * ss, py = a.oy + a.uy * al + ny * ss;
      x0 = std::min(x0, px), y0 = std::min(y0, py), x1 = std::max(x1, px), y1 = std::max(y1, py);
    }
  }
  return cv::Rect(cv::Point(int(std::floor(x0)), int(std::floor(y0))),
                  cv::Point(int(std::ceil(x1)) + 1, int(std::ceil(y1)) + 1));
}
}  // namespace

void computeBoxes(Artefact& a) {
  switch (a.type) {
    case ArtefactType::Tear:
      a.bbox = boxOf(a, -0.65f * a.width, 0.65f * a.width, a.halfLen);
      a.influence = boxOf(a, -0.65f * a.width - 8 * a.falloff, 0.65f * a.width + 8 * a.falloff, a.halfLen);
      break;
    case ArtefactType::Fold:
      a.bbox = boxOf(a, 0, a.width, a.halfLen);
      a.influence = boxOf(a, -1, a.width + 8 * a.falloff, a.halfLen);
      break;
    case ArtefactType::Compression:
      a.bbox = boxOf(a, -a.width, a.width, a.halfLen);
      a.influence = boxOf(a, -3.5f * a.width, 3.5f * a.width, a.halfLen);
      break;
    case ArtefactType::Missing: {  // the bounding box of the (rotated) ellipse, ragged edge included
      const float nx = -a.uy, ny = a.ux, k = 1.12f;
      const float ex = k * std::hypot(a.halfLen * a.ux, a.width * nx),
                  ey = k * std::hypot(a.halfLen * a.uy, a.width * ny);
      a.bbox = cv::Rect(cv::Point(int(std::floor(a.ox - ex)), int(std::floor(a.oy - ey))),
                        cv::Point(int(std::ceil(a.ox + ex)) + 1, int(std::ceil(a.oy + ey)) + 1));
      a.influence = a.bbox;
    } break;
  }
}

}  // namespace wsi::synth
