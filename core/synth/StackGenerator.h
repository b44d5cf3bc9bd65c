#pragma once
// The synthetic serial-section stack generator: writes OUT/section-NN.tif (pyramidal tiled JPEG
// TIFF), OUT/masks/section-NN_vK.png (lumen masks) and OUT/ground_truth.json (see docs of the
// output contract in GroundTruth.cpp), all deterministic for a seed.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/synth/SynthParams.h"

namespace wsi {

struct SynthGroundTruthSummary {
  std::string outDir;
  int sections = 0;
  int width = 0, height = 0;
  int vessels = 0;    // tubes, branches included
  int artefacts = 0;  // tissue artefacts over all sections (debris not counted)
  double seconds = 0;
  std::vector<std::string> files;  // section files, in order
};

// Throws UsageError for invalid params, IoError when a file cannot be written, Cancelled.
SynthGroundTruthSummary generateStack(const SynthParams& params, const std::string& outDir, Progress& progress);

// --- in memory, for tests: exactly what generateStack writes, without files ---
// RGB CV_8UC3 pixels of `rect` (level-0 px) of section `section` (0-based).
cv::Mat renderSynthRegion(const SynthParams& params, int section, const cv::Rect& rect);

struct SynthVesselMask {
  std::string id;
  cv::Mat mask;       // CV_8U 0/255, level 0
  cv::Point offset;   // top-left in the section
  int contentPx = 0;  // lumen pixels covered by the lumen's content (plasma, cells)
};
// The ground truth JSON; `masks` (if given) receives the masks per section in the JSON's order.
Json synthGroundTruth(const SynthParams& params, std::vector<std::vector<SynthVesselMask>>* masks = nullptr,
                      Progress& progress = Progress::none());

}  // namespace wsi
