#pragma once
// A folder of registered masks of one ROI, as `wsistack-cli lumen` writes it and `wsistack-cli
// mesh` reads it: DIR/masks.json (ROI name, box, downsample, mpp, one entry per section) and
// DIR/section-NN.png (CV_8U 0/255, registered ROI frame, NN 1-based; none for a section without mask).
#include <string>
#include <vector>

#include "core/lumen/LumenReport.h"
#include "core/lumen/RegisteredMasks.h"

namespace wsi {

// `slides` and `reports` (optional) are recorded next to each section (a report as "lumen": {status,
// how, flags, area_px, …}). IoError naming the file on failure.
void writeMaskFolder(const std::string& dir, const RegisteredMasks& masks, const std::vector<std::string>& slides = {},
                     const std::vector<LumenSectionReport>& reports = {});
// IoError naming masks.json or a PNG when missing, malformed or of the wrong size, and naming the
// field when the box, downsample or mpp is absurd (negative, zero, beyond 10^3).
RegisteredMasks readMaskFolder(const std::string& dir);
// The sections (1-based) whose recorded lumen report says `flagged` (a leak, an implausible area or
// shape), with the first flag of each; empty for a folder without reports. IoError as above.
std::vector<std::pair<int, std::string>> flaggedMaskSections(const std::string& dir);

}  // namespace wsi
