#include "core/lumen/LumenSegmenter.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/metrics/Dice.h"
#include "tests/core/lumen/LumenTestUtil.h"

namespace wsi {
namespace {

struct Scores {
  std::vector<double> own, merged;
};

// Segments every truth vessel of the tiny stack with the true transforms (reference = section 0).
Scores segmentTiny(double downsample) {
  const GroundTruth truth = readGroundTruth(test::tinyStackDir());
  Scores s;
  for (size_t v = 0; v < truth.vessels.size(); ++v) {
    RoiFrame f = test::truthFrame(truth, int(v), 0, downsample);
    f.sizes0.assign(f.files.size(), cv::Size(1024, 1024));
    std::vector<std::string> notes;
    const RegisteredMasks masks = segmentLumen(f, LumenParams{}, Progress::none(), std::nullopt, &notes);
    for (size_t k = 0; k < masks.sections.size(); ++k) {
      const cv::Mat own = test::truthMask(truth, f, k, f.roi.name, false);
      const cv::Mat merged = test::truthMask(truth, f, k, f.roi.name, true);
      if (own.empty()) continue;
      s.own.push_back(dice(masks.sections[k], own));
      s.merged.push_back(dice(masks.sections[k], merged));
      std::cout << "[ measured ] " << f.roi.name << " section " << k + 1 << ": dice own " << s.own.back()
                << ", merged lumen " << s.merged.back() << " (" << notes[k] << ")\n";
    }
  }
  return s;
}

TEST(LumenSegmenter, TinyStackReachesDiceAgainstTheTruthLumen) {
  const Scores s = segmentTiny(1.0);
  ASSERT_FALSE(s.merged.empty());
  const auto [mn, mx] = std::minmax_element(s.merged.begin(), s.merged.end());
  std::cout << "[ measured ] merged-lumen Dice min " << *mn << " median " << median(s.merged) << " max " << *mx << "\n";
  EXPECT_GE(median(s.merged), 0.85);
  EXPECT_GE(*mn, 0.85);
}

}  // namespace
}  // namespace wsi
