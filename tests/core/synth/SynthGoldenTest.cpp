// The existing presets must render exactly as before the stain protocols existed: FNV-1a hashes of
// whole sections of the tiny preset, recorded from the generator before that change (commit e6bf096).
// A deliberate change of the default rendering must update them and say so in its commit. Updated
// once since: vessels that find no place 4 x their radii apart take the farthest draw, not the last
// (which could merge two lumens).
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/synth/StackGenerator.h"

namespace wsi {
namespace {

uint64_t fnv1a(const cv::Mat& m) {
  uint64_t h = 1469598103934665603ULL;
  for (int y = 0; y < m.rows; ++y) {
    const uint8_t* p = m.ptr<uint8_t>(y);
    for (size_t i = 0; i < m.cols * m.elemSize(); ++i) h = (h ^ p[i]) * 1099511628211ULL;
  }
  return h;
}

}  // namespace

TEST(SynthGolden, TinyPresetRendersAsBeforeTheStainProtocols) {
  const SynthParams p = synthPreset("tiny");
  const uint64_t expected[] = {0x555f9224289dfca6ULL, 0x61d4f6e41924f87fULL};
  for (int s = 0; s < 2; ++s) {
    const uint64_t h = fnv1a(renderSynthRegion(p, s, cv::Rect(0, 0, p.width, p.height)));
    std::printf("section %d: 0x%016llxULL\n", s, static_cast<unsigned long long>(h));
    EXPECT_EQ(h, expected[s]) << "section " << s;
  }
}

TEST(SynthGolden, DemoPresetRendersAsBeforeTheStainProtocols) {
  const SynthParams p = synthPreset("demo");
  const uint64_t h = fnv1a(renderSynthRegion(p, 3, cv::Rect(1536, 1536, 1024, 1024)));
  std::printf("demo: 0x%016llxULL\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x64fdba081e7d48d6ULL);
}

}  // namespace wsi
