#pragma once
// A generated tiny stack shared by the lumen tests (written once per test binary run) and its
// ground-truth masks warped into a registered ROI frame the same way segmentation sees the slides.
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/lumen/RoiFrame.h"
#include "core/lumen/TruthLumen.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"

namespace wsi::test {

inline const std::string& tinyStackDir() {
  static const std::string dir = [] {
    // ctest runs tests in parallel processes: generate privately, then rename into place once.
    namespace fs = std::filesystem;
    const fs::path d = fs::path(WSI_TEST_TMP_DIR) / "lumen" / "tiny";
    if (fs::is_regular_file(d / "ground_truth.json")) return d.string();
    const fs::path mine = d.string() + ".tmp" + std::to_string(::getpid());
    fs::remove_all(mine);
    generateStack(synthPreset("tiny"), mine.string(), Progress::none());
    std::error_code ec;
    fs::rename(mine, d, ec);
    if (ec) fs::remove_all(mine);
    return d.string();
  }();
  return dir;
}

// The frame of truth vessel `v` with the true transforms into section `ref`.
inline RoiFrame truthFrame(const GroundTruth& truth, int v, int ref, double downsample) {
  RoiFrame f;
  f.roi = {truth.vessels[size_t(v)].id, truth.vessels[size_t(v)].roi};
  f.reference = ref;
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    f.files.push_back(truth.sections[i].file);
    f.toRef.push_back(truth.trueToRef(int(i), ref));
  }
  f.downsample = downsample;
  f.mppX = f.mppY = truth.mpp;
  return f;
}

// Truth lumen of vessel `id` in section k in the frame (core/lumen/TruthLumen.h).
inline cv::Mat truthMask(const GroundTruth& truth, const RoiFrame& f, size_t k, const std::string& id, bool merged) {
  return truthLumen(truth, f, k, id, merged);
}

}  // namespace wsi::test
