#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>

#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"
#include "tests/core/export/ExportFixture.h"

using namespace wsi;
using wsi::testing::ExportFixture;
using wsi::testing::TiffFile;
namespace fs = std::filesystem;

namespace {

std::map<std::string, std::string> parseImagejDescription(const std::string& d) {
  std::map<std::string, std::string> kv;
  std::istringstream s(d);
  for (std::string line; std::getline(s, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

std::string attribute(const std::string& xml, const std::string& element, const std::string& name) {
  std::smatch m;
  const std::regex re("<" + element + "\\b[^>]*\\s" + name + "=\"([^\"]*)\"");
  return std::regex_search(xml, m, re) ? m[1].str() : std::string("(missing)");
}

float tagFloat(TIFF* t, uint32_t tag) {
  float v = 0;
  TIFFGetField(t, tag, &v);
  return v;
}

class StackExportTest : public ExportFixture {};

}  // namespace

TEST_F(StackExportTest, RoiStackReopensWithImageJTagsAndThePixelsOfRenderWarped) {
  const ExportInput in = input();
  ExportParams p;
  p.roi = in.transforms.rois[1].name;
  p.sectionThicknessUm = 3.5;
  const std::string out = outDir("roi-imagej");
  const ExportResult r = runExport(in, p, out, Progress::none());
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(fs::path(r.files[0]).filename().string(), "roi-" + p.roi + ".tif");
  TiffFile f(r.files[0]);
  ASSERT_TRUE(f.tif);
  const int n = int(in.transforms.files.size());
  EXPECT_EQ(f.pages(), n);
  const auto kv = parseImagejDescription(f.description());
  EXPECT_EQ(kv.at("images"), std::to_string(n));
  EXPECT_EQ(kv.at("slices"), std::to_string(n));
  EXPECT_EQ(kv.at("unit"), "micron");
  EXPECT_DOUBLE_EQ(std::stod(kv.at("spacing")), 3.5);
  EXPECT_EQ(f.description().rfind("ImageJ=", 0), 0u);
  const cv::Rect box = in.transforms.rois[1].box0;
  for (int k = 0; k < n; ++k) {
    const cv::Mat page = f.page(k);
    const cv::Mat expected = renderWarped(*openSlide(in.transforms.files[size_t(k)]),
                                          in.transforms.finalToRef[1][size_t(k)], 1, cv::Rect2d(box));
    ASSERT_EQ(page.size(), box.size()) << k;
    EXPECT_EQ(cv::norm(page, expected, cv::NORM_INF), 0) << "section " << k;
  }
  // ImageJ reads an uncompressed "images=N" file as N contiguous images after the first page's
  // data (it ignores the other IFDs): the pages must be stored back to back.
  const uint64_t pageBytes = uint64_t(box.area()) * 3;
  TIFF* raw = TIFFOpen(r.files[0].c_str(), "rc");  // "c": no strip chopping, the file's own strips
  ASSERT_TRUE(raw);
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(TIFFSetDirectory(raw, uint16_t(k)));
    ASSERT_EQ(TIFFNumberOfStrips(raw), 1u);
    const uint64_t* offsets = nullptr;
    ASSERT_TRUE(TIFFGetField(raw, TIFFTAG_STRIPOFFSETS, &offsets));
    EXPECT_EQ(offsets[0], 8 + pageBytes * uint64_t(k)) << "page " << k;
  }
  TIFFClose(raw);
  TIFFSetDirectory(f.tif, 0);
  uint16_t unit = 0;
  TIFFGetField(f.tif, TIFFTAG_RESOLUTIONUNIT, &unit);
  EXPECT_EQ(unit, RESUNIT_NONE);  // ImageJ: pixels per `unit` of the description
  EXPECT_NEAR(tagFloat(f.tif, TIFFTAG_XRESOLUTION), 1.0 / s_truth.mpp, 1e-4);
  EXPECT_NEAR(tagFloat(f.tif, TIFFTAG_YRESOLUTION), 1.0 / s_truth.mpp, 1e-4);
}

TEST_F(StackExportTest, WholeStackAsOmeTiffHasTheSizesInTheXmlAndBandedPixels) {
  const ExportInput in = input();
  ExportParams p;
  p.kind = ExportKind::WholeStack;
  p.format = StackFormat::OmeTiff;
  p.downsample = 4;
  p.deflate = true;
  p.bandMegabytes = 0.05;  // ~68 rows per band: several bands per page
  const ExportResult r = runExport(in, p, outDir("whole-ome"), Progress::none());
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(fs::path(r.files[0]).filename().string(), "whole-stack.ome.tif");
  TiffFile f(r.files[0]);
  const int n = int(in.transforms.files.size());
  ASSERT_EQ(f.pages(), n);
  const std::string xml = f.description();
  EXPECT_EQ(attribute(xml, "Pixels", "SizeX"), "256");
  EXPECT_EQ(attribute(xml, "Pixels", "SizeY"), "256");
  EXPECT_EQ(attribute(xml, "Pixels", "SizeZ"), std::to_string(n));
  EXPECT_EQ(attribute(xml, "Pixels", "SizeC"), "3");
  EXPECT_EQ(attribute(xml, "Pixels", "DimensionOrder"), "XYCZT");
  EXPECT_NEAR(std::stod(attribute(xml, "Pixels", "PhysicalSizeX")), 4 * s_truth.mpp, 1e-9);
  EXPECT_NEAR(std::stod(attribute(xml, "Pixels", "PhysicalSizeZ")), 4, 1e-9);
  EXPECT_EQ(attribute(xml, "Pixels", "PhysicalSizeXUnit"), "µm");
  int tiffData = 0;
  const std::regex tiffDataRe("<TiffData IFD=\"(\\d+)\"[^>]*FirstZ=\"(\\d+)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tiffDataRe); it != std::sregex_iterator();
       ++it, ++tiffData)
    EXPECT_EQ((*it)[1].str(), (*it)[2].str());
  EXPECT_EQ(tiffData, n);
  EXPECT_NE(xml.find("</OME>"), std::string::npos);
  for (int k = 0; k < n; ++k) {
    const cv::Mat page = f.page(k);
    const cv::Mat expected = renderWarped(*openSlide(in.transforms.files[size_t(k)]),
                                          in.transforms.wholeToRef[size_t(k)], 4, cv::Rect2d(0, 0, 1024, 1024));
    ASSERT_EQ(page.size(), expected.size());
    cv::Mat diff;
    cv::absdiff(page, expected, diff);
    EXPECT_LT(cv::mean(diff)[0], 0.5) << "section " << k;  // bands sample the same grid
  }
}

// Level 0 in bands of ~100 rows and blocks of 300 columns: the same grid as one renderWarped call.
TEST_F(StackExportTest, BandsAndBlocksSampleTheSameGridAsOneRender) {
  const ExportInput in = input();
  ExportParams p;
  p.kind = ExportKind::WholeStack;
  p.bandMegabytes = 0.3;
  p.blockColumns = 300;
  const ExportResult r = runExport(in, p, outDir("blocks"), Progress::none());
  TiffFile f(r.files.at(0));
  const int k = 1;
  const cv::Mat expected =
      renderWarped(*openSlide(in.transforms.files[k]), in.transforms.wholeToRef[k], 1, cv::Rect2d(0, 0, 1024, 1024));
  const cv::Mat page = f.page(k);
  ASSERT_EQ(page.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(page, expected, diff);
  EXPECT_LT(cv::mean(diff)[0], 0.05);
  // No seam: the rows and columns at block/band borders are no worse than the rest.
  cv::Mat col;
  cv::reduce(diff, col, 0, cv::REDUCE_AVG, CV_64F);  // per column (and channel)
  double worstCol = 0;
  cv::minMaxLoc(col.reshape(1), nullptr, &worstCol);
  EXPECT_LT(worstCol, 0.5) << "a column (a block border?) differs much more than the mean " << cv::mean(diff)[0];
}

TEST_F(StackExportTest, MasksAndDiceFromRegisteredMasks) {
  ExportInput in = input();
  RegisteredMasks m;
  m.roiName = "v1";
  m.box0 = {100, 100, 64, 48};
  m.downsample = 2;
  m.mppX = m.mppY = 0.5;
  for (int k = 0; k < 3; ++k) {
    cv::Mat s(m.maskSize(), CV_8UC1, cv::Scalar(0));
    cv::rectangle(s, cv::Rect(4, 4, 10 + 4 * k, 10), cv::Scalar(255), cv::FILLED);
    m.sections.push_back(s);
  }
  m.sections.emplace_back();  // a section without a mask
  in.masks = {m};
  ExportParams p;
  p.kind = ExportKind::Masks;
  const ExportResult r = runExport(in, p, outDir("masks"), Progress::none());
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.warnings.size(), 1u);
  TiffFile f(r.files[0]);
  ASSERT_EQ(f.pages(), 4);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(cv::norm(f.page(k), m.sections[size_t(k)], cv::NORM_INF), 0) << k;
  EXPECT_EQ(cv::countNonZero(f.page(3)), 0);
  EXPECT_NEAR(tagFloat(f.tif, TIFFTAG_XRESOLUTION), 1.0, 1e-6);  // 1 / (0.5 µm × 2)

  p.kind = ExportKind::Dice;
  const ExportResult d = runExport(in, p, outDir("dice"), Progress::none());
  ASSERT_EQ(d.files.size(), 2u);  // dice.csv, dice.json
  const std::string csv = [&] {
    std::ifstream s(d.files[0]);
    return std::string(std::istreambuf_iterator<char>(s), {});
  }();
  // |A|=100, |B|=140, overlap 100 -> 200/240; then 140 vs 180 -> 280/320; no mask -> empty
  EXPECT_NE(csv.find("v1,1,1,2,0.833333\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("v1,2,2,3,0.875\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("v1,3,3,4,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("v1,mean,,,0.854167\n"), std::string::npos) << csv;
}

TEST_F(StackExportTest, TransformsJsonReloadsToTheSameMatrices) {
  StackRegistration reg;
  const ExportInput truth = input();
  reg.reference = 0;
  reg.files = truth.transforms.files;
  reg.rois = truth.transforms.rois;
  reg.wholeToRef = truth.transforms.wholeToRef;
  reg.regionalToRef = truth.transforms.regionalToRef;
  reg.finalToRef = truth.transforms.finalToRef;
  reg.finalToRef[0][2](0, 2) += 1.25;  // distinct from regional
  reg.sliceStatus.assign(reg.files.size(), StageStatus::Ok);
  ExportParams p;
  p.kind = ExportKind::Transforms;
  const ExportResult r =
      runExport(exportInputFrom(reg, RegistrationParams{}), p, outDir("transforms"), Progress::none());
  ASSERT_EQ(r.files.size(), 1u);
  const StackTransforms back = readTransformsJson(r.files[0]);
  ASSERT_EQ(back.files, reg.files);
  for (size_t i = 0; i < reg.files.size(); ++i) {
    EXPECT_LT((back.wholeToRef[i] - reg.wholeToRef[i]).cwiseAbs().maxCoeff(), 1e-12);
    for (size_t roi = 0; roi < reg.rois.size(); ++roi)
      EXPECT_LT((back.finalToRef[roi][i] - reg.finalToRef[roi][i]).cwiseAbs().maxCoeff(), 1e-12);
  }
}
