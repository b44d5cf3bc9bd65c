#pragma once
// A tiny generated stack (4 sections of 1024², rotated) with its true transforms as the
// registration, shared by the export tests; and a libtiff reader for what the exports write.
#include <gtest/gtest.h>

#include <tiffio.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/export/Export.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"

namespace wsi::testing {

class ExportFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    namespace fs = std::filesystem;
    s_dir = std::string(WSI_TEST_TMP_DIR) + "/export-tiny";
    if (!fs::exists(s_dir + "/ground_truth.json")) {
      const std::string mine = s_dir + ".tmp" + std::to_string(::getpid());
      generateStack(synthPreset("tiny"), mine, Progress::none());
      std::error_code ec;
      fs::rename(mine, s_dir, ec);
      if (ec) fs::remove_all(mine);
    }
    s_truth = readGroundTruth(s_dir);
  }
  // The truth as a registration: every ROI and the whole tissue use the true rigid transforms.
  static ExportInput input() {
    StackTransforms t;
    t.reference = 0;
    for (size_t i = 0; i < s_truth.sections.size(); ++i) {
      t.files.push_back(s_truth.sections[i].file);
      t.wholeToRef.push_back(s_truth.trueToRef(int(i), 0));
    }
    for (const auto& v : s_truth.vessels) t.rois.push_back({v.id, v.roi});
    t.regionalToRef.assign(t.rois.size(), t.wholeToRef);
    t.finalToRef = t.regionalToRef;
    ExportInput in;
    in.transforms = t;
    in.transformsJson = {{"format", "test"}};
    in.inputs = t.files;
    return in;
  }
  // A fresh output folder path (not created) for this test.
  static std::string outDir(const std::string& name) {
    const std::string d = std::string(WSI_TEST_TMP_DIR) + "/export-out-" + std::to_string(::getpid()) + "/" + name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(std::filesystem::path(d).parent_path());
    return d;
  }

  static std::string s_dir;
  static GroundTruth s_truth;
};
inline std::string ExportFixture::s_dir;
inline GroundTruth ExportFixture::s_truth;

// Reading back a multi-page 8-bit TIFF.
struct TiffFile {
  explicit TiffFile(const std::string& path) : tif(TIFFOpen(path.c_str(), "r")) {}
  ~TiffFile() {
    if (tif) TIFFClose(tif);
  }
  int pages() {
    TIFFSetDirectory(tif, 0);
    int n = 1;
    while (TIFFReadDirectory(tif)) ++n;
    return n;
  }
  cv::Mat page(int k) {
    if (!TIFFSetDirectory(tif, uint16_t(k))) return {};
    uint32_t w = 0, h = 0;
    uint16_t spp = 1;
    TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w);
    TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h);
    TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
    cv::Mat m(int(h), int(w), spp == 3 ? CV_8UC3 : CV_8UC1);
    for (uint32_t r = 0; r < h; ++r)
      if (TIFFReadScanline(tif, m.ptr(int(r)), r, 0) < 0) return {};
    return m;
  }
  std::string description() {
    TIFFSetDirectory(tif, 0);
    const char* d = nullptr;
    return TIFFGetField(tif, TIFFTAG_IMAGEDESCRIPTION, &d) && d ? d : "";
  }
  TIFF* tif;
};

}  // namespace wsi::testing
