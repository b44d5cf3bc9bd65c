// libFuzzer target: the lumen mask importer (core/lumen/MaskImport.h). The input is the mask file
// of section 2 of a two-section frame (1024² slides, ROI 400,400,200,200); the first byte picks the
// frame kind ("full-slide" or "roi") and a section transform (identity or a rotation).
#include <filesystem>

#include "core/lumen/MaskImport.h"
#include "fuzz/FuzzUtil.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const std::string dir = wsi::fuzz::scratchPath("masks");
  static const bool made = std::filesystem::create_directories(dir) || true;
  (void)made;
  wsi::fuzz::writeFile(dir + "/section-02_mask.png", data + 1, size - 1);
  wsi::RoiFrame frame;
  frame.roi = {"v1", cv::Rect(400, 400, 200, 200)};
  frame.files = {"/nonexistent/section-01.tif", "/nonexistent/section-02.tif"};
  frame.toRef = {wsi::Transform::Identity(), wsi::Transform::Identity()};
  if (data[0] & 2) frame.toRef[1] << 0, -1, 1024, 1, 0, 0, 0, 0, 1;  // 90° about the origin, shifted
  frame.sizes0 = {cv::Size(1024, 1024), cv::Size(1024, 1024)};
  frame.downsample = (data[0] & 4) ? 2 : 1;
  wsi::MaskImportParams params;
  params.frame = (data[0] & 1) ? wsi::MaskFrame::Roi : wsi::MaskFrame::FullSlide;
  wsi::fuzz::expectOnlyWsiErrors("matchMaskFiles+importMasks", [&] {
    wsi::MaskImportReport report = wsi::matchMaskFiles(frame.files, dir, params);
    const wsi::RegisteredMasks m = wsi::importMasks(frame, report, params);
    if (m.sections.size() != 2) throw std::runtime_error("importMasks: wrong section count");
  });
  return 0;
}
