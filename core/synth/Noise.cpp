#include "core/synth/Noise.h"

namespace wsi::synth {

NoiseTable::NoiseTable(int log2Side, int cell, uint64_t seed)
    : m_data(static_cast<size_t>(1) << (2 * log2Side)), m_side(1 << log2Side), m_mask((1u << log2Side) - 1) {
  const int n = m_side / cell;  // lattice nodes per side (wraps)
  for (int y = 0; y < m_side; ++y)
    for (int x = 0; x < m_side; ++x) {
      const int ix = x / cell, iy = y / cell;
      const float tx = smooth(float(x % cell) / float(cell)), ty = smooth(float(y % cell) / float(cell));
      auto node = [&](int i, int j) { return unit(hash3((i % n), (j % n), 0, seed)); };
      const float a = node(ix, iy), b = node(ix + 1, iy), c = node(ix, iy + 1), d = node(ix + 1, iy + 1);
      const float v = (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
      m_data[static_cast<size_t>(y) * m_side + x] = static_cast<uint8_t>(v * 255.0f + 0.5f);
    }
}

}  // namespace wsi::synth
