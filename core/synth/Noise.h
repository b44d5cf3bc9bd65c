#pragma once
// Deterministic hashing and value noise for the synthetic tissue. Everything is a pure function of
// integer lattice coordinates and a seed, so any tile can be rendered in any order on any thread.
#include <cmath>
#include <cstdint>
#include <vector>

namespace wsi::synth {

inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

inline uint64_t hash3(int64_t x, int64_t y, int64_t z, uint64_t seed) {
  uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ static_cast<uint64_t>(x));
  h = mix64(h ^ static_cast<uint64_t>(y) * 0x632be59bd9b4e019ULL);
  return mix64(h ^ static_cast<uint64_t>(z) * 0x8cb92ba72f3d8dd7ULL);
}

// Uniform in [0, 1) from a hash (the top 24 bits).
inline float unit(uint64_t h) { return static_cast<float>(h >> 40) * (1.0f / 16777216.0f); }

inline float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

// 3D value noise in [0, 1] with lattice period `cell` (same units as x, y, z).
inline float valueNoise3(double x, double y, double z, double cell, uint64_t seed) {
  const double fx = x / cell, fy = y / cell, fz = z / cell;
  const int64_t ix = static_cast<int64_t>(std::floor(fx)), iy = static_cast<int64_t>(std::floor(fy)),
                iz = static_cast<int64_t>(std::floor(fz));
  const float tx = smooth(static_cast<float>(fx - ix)), ty = smooth(static_cast<float>(fy - iy)),
              tz = smooth(static_cast<float>(fz - iz));
  float c[2];
  for (int k = 0; k < 2; ++k) {
    const float a = unit(hash3(ix, iy, iz + k, seed)), b = unit(hash3(ix + 1, iy, iz + k, seed));
    const float d = unit(hash3(ix, iy + 1, iz + k, seed)), e = unit(hash3(ix + 1, iy + 1, iz + k, seed));
    const float top = a + (b - a) * tx, bottom = d + (e - d) * tx;
    c[k] = top + (bottom - top) * ty;
  }
  return c[0] + (c[1] - c[0]) * tz;
}

// A periodic 2D value-noise texture of side 2^log2Side texels (1 texel = 1 level-0 px), 8-bit,
// lattice period `cell` texels. Sampled by nearest texel with wrap-around: one load per pixel.
class NoiseTable {
 public:
  NoiseTable() = default;
  NoiseTable(int log2Side, int cell, uint64_t seed);
  float at(int x, int y) const {
    return m_data[(static_cast<unsigned>(y) & m_mask) * m_side + (x & m_mask)] * (1.0f / 255.0f);
  }

 private:
  std::vector<uint8_t> m_data;
  int m_side = 0;
  unsigned m_mask = 0;
};

}  // namespace wsi::synth
