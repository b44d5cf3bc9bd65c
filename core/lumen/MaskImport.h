#pragma once
// Importing per-section lumen masks drawn elsewhere (PNG/TIFF, 0 = outside, non-zero = lumen) into
// the registered ROI frame. Two kinds of mask file:
//  - "full-slide": the mask covers the whole slide at any resolution (a level, a thumbnail); it is
//    scaled to level 0 by the size ratio against the slide's level-0 size, then warped with the
//    section's transform into the registered ROI;
//  - "roi": the mask already covers the registered ROI box (as `wsistack-cli lumen` writes them, or
//    as drawn on the registered ROI view); it is resized to the mask size.
// Files are matched to sections by a name pattern or by order; the report says what matched.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/lumen/RoiFrame.h"

namespace wsi {

// full-slide: a mask of the whole slide at any resolution (scaled to level 0) | roi: of the registered ROI box
enum class MaskFrame { FullSlide, Roi };
template <>
struct EnumNames<MaskFrame> {
  static constexpr std::pair<MaskFrame, std::string_view> names[] = {{MaskFrame::FullSlide, "full-slide"},
                                                                     {MaskFrame::Roi, "roi"}};
};

struct MaskImportParams {
  // File name in the mask folder; {stem} = slide file name without its extension, {index} = 1-based
  // position in the stack, {index0} = 0-based, {index2}/{index3} = 1-based zero-padded, {roi} = ROI
  // name. "order" = the folder's image files in natural order, one per section.
  std::string pattern = "{stem}_mask.png";
  MaskFrame frame = MaskFrame::FullSlide;
  double maxAspectMismatch = 0.02;  // relative difference of the width and height scale factors
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(MaskImportParams, pattern, frame, maxAspectMismatch)

struct MaskMatch {
  int section = 0;
  std::string slide;     // slide file
  std::string maskFile;  // matched mask file, empty when none
  // "matched", "no file <name>", and the warnings (not errors) "empty mask" (all zero) and "no lumen
  // inside the ROI" (the mask has lumen, none of it in the ROI).
  std::string note;
  bool warning = false;  // the note is one of the warnings
};

struct MaskImportReport {
  std::vector<MaskMatch> sections;
  std::vector<std::string> unusedFiles;  // image files in the folder that no section took
  int matched() const;
  std::string text() const;  // one line per section, then the unused files
};

// Which file belongs to which section (reads no pixels). UsageError for a bad pattern; IoError
// when the folder does not exist.
MaskImportReport matchMaskFiles(const std::vector<std::string>& slides, const std::string& maskDir,
                                const MaskImportParams& params, const std::string& roiName = {});

// Reads the matched files and warps them into the frame. IoError naming the file when it is
// unreadable or its size / aspect ratio does not fit the slide (full-slide) or the ROI (roi);
// an all-zero mask is kept (an empty lumen) and marked "empty mask" in the report.
RegisteredMasks importMasks(const RoiFrame& frame, MaskImportReport& report, const MaskImportParams& params);

// One mask image placed into the frame for section `k` (the pixel work of importMasks).
cv::Mat maskToFrame(const RoiFrame& frame, int k, const cv::Mat& mask, const MaskImportParams& params,
                    const std::string& file);

}  // namespace wsi
