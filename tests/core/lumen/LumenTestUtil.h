#pragma once
// A generated tiny stack shared by the lumen tests (written once per test binary run) and its
// ground-truth masks warped into a registered ROI frame the same way segmentation sees the slides.
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/lumen/RoiFrame.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/WarpedRegion.h"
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

// Truth lumen of vessel `id` in section k warped into the frame; with `merged`, the union of every
// vessel's truth lumen restricted to the connected parts that touch vessel `id`'s lumen (what the
// image shows when two lumens touch: one bright region).
inline cv::Mat truthMask(const GroundTruth& truth, const RoiFrame& f, size_t k, const std::string& id, bool merged) {
  const cv::Rect2d box = frameRect(f);
  cv::Mat own, all;
  for (const auto& v : truth.sections[k].vessels) {
    const cv::Mat m = cv::imread(v.maskPath, cv::IMREAD_GRAYSCALE);
    const cv::Mat w = renderWarpedMask(m, v.maskOffset, f.toRef[k], f.downsample, box);
    all = all.empty() ? w.clone() : (all | w);
    if (v.id == id) own = w;
  }
  if (own.empty()) return {};
  if (!merged) return own;
  cv::Mat labels;
  const int n = cv::connectedComponents(all, labels, 8, CV_32S);
  cv::Mat out = cv::Mat::zeros(own.size(), CV_8UC1);
  for (int l = 1; l < n; ++l) {
    const cv::Mat part = labels == l;
    if (cv::countNonZero(part & own) > 0) out |= part;
  }
  return out;
}

}  // namespace wsi::test
