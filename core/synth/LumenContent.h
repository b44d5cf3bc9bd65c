#pragma once
// What a lumen holds: plasma (a pale, finely granular mass that has shrunk from the wall, leaving a
// white rim), red cells (biconcave discs of ~7 µm) and a few leukocytes. Only ever drawn inside the
// lumen, so the ground-truth lumen mask (what the wall encloses) is the same with or without it.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/synth/Noise.h"
#include "core/synth/StainProtocol.h"

namespace wsi::synth {

// One section's content of one lumen, in lumen units (the lumen is the unit disc; a tilted vessel's
// ellipse is already undone by the caller). fill = 0: an empty lumen.
struct ContentSlice {
  float fill = 0;         // radius of the content mass
  float ox = 0, oy = 0;   // its centre
  float rim = 0.08f;      // the retraction gap along the wall
  float cellDensity = 0;  // probability of a red cell per lattice cell
};

// The red-cell lattice of a section: block px, one candidate cell per lattice cell (cells may
// overlap their neighbours', so every pixel looks at its 2×2 nearest lattice cells).
struct CellLattice {
  float cell = 15, cellInv = 1.f / 15, rMin = 6.4f, rMax = 7.5f;
  uint64_t seed = 0;
  int layer = 0;  // a new set of cells for every section (cells are 2 µm thick, sections 4 µm apart)
};

namespace content {

inline float step01(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

// Strength (0..1) of red cell or leukocyte at block (bx, by); `leukocyte` says which.
inline float cellAt(const CellLattice& L, float density, float bx, float by, bool& leukocyte) {
  const float gx = bx * L.cellInv - 0.5f, gy = by * L.cellInv - 0.5f;
  const int ix = int(std::floor(gx)), iy = int(std::floor(gy));
  float best = 0.f;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const uint64_t h = hash3(ix + i, iy + j, L.layer, L.seed);
      const float pick = unit(h);
      const bool leuko = pick > 0.985f;
      if (pick >= density && !leuko) continue;
      const float r = (leuko ? 1.3f : 1.f) * (L.rMin + (L.rMax - L.rMin) * unit(mix64(h + 1)));
      const float jit = leuko ? 0.7f : 1.f;  // radius + offset <= one lattice cell: the 2x2 cells see it all
      const float cx = (float(ix + i) + 0.5f + jit * (unit(mix64(h + 2)) - 0.5f)) * L.cell;
      const float cy = (float(iy + j) + 0.5f + jit * (unit(mix64(h + 3)) - 0.5f)) * L.cell;
      const float ang = 6.2831853f * unit(mix64(h + 4)), aspect = 0.55f + 0.45f * unit(mix64(h + 5));
      const float dx = bx - cx, dy = by - cy, ca = std::cos(ang), sa = std::sin(ang);
      const float u = (dx * ca + dy * sa) / r, v = (dy * ca - dx * sa) / (r * aspect), q = u * u + v * v;
      if (q >= 1.f) continue;
      const float edge = std::min(1.f, (1.f - q) * r * 0.5f);                        // ~1 px soft edge
      const float s = leuko ? edge : edge * (0.7f + 0.35f * step01(0.1f, 0.6f, q));  // paler centre
      if (s > best) best = s, leukocyte = leuko;
    }
  return best;
}

// Adds the content at lumen point (ux, uy) to k; rr = the lumen radius in px here, med/fine the noise
// values at the pixel. Returns true where content covers the pixel.
inline bool addContent(const ContentSlice& c, const CellLattice& L, const StainProtocol& P, float ux, float uy,
                       float rr, float bx, float by, float med, float fine, Conc& k) {
  const float wobble = 0.12f * (med - 0.5f);
  const float toMass = c.fill + wobble - std::hypot(ux - c.ox, uy - c.oy);
  const float toRim = 1.f - c.rim + wobble - std::hypot(ux, uy);
  const float inside = std::min(toMass, toRim) * rr;  // px inside the content's edge
  if (inside <= 0.f) return false;
  const float a = std::min(1.f, inside * 0.5f) * (0.65f + 0.7f * fine * med);  // granular plasma
  k.h += a * P.plasma.h, k.e += a * P.plasma.e, k.d += a * P.plasma.d, k.n += a * P.plasma.n;
  const float fleck = 0.3f * step01(0.84f, 0.95f, fine) * med;  // cell debris in the plasma
  k.h += fleck * P.leukocyte.h, k.e += fleck * P.leukocyte.e, k.n += fleck * 0.1f;
  bool leuko = false;
  const float cell = cellAt(L, c.cellDensity, bx, by, leuko) * std::min(1.f, inside * 0.4f);
  if (cell > 0.f) {
    const Conc& s = leuko ? P.leukocyte : P.redCell;
    const float g = leuko ? cell * (0.6f + 0.6f * fine) : cell;
    k.h += g * s.h, k.e += g * s.e, k.d += g * s.d, k.r += g * s.r, k.n += g * s.n, k.b += g * s.b;
  }
  return true;
}

}  // namespace content
}  // namespace wsi::synth
