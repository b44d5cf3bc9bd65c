#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include <iostream>
#include <opencv2/imgproc.hpp>

#include "core/export/ElastixExport.h"
#include "core/field/FieldRender.h"
#include "core/io/SlideFactory.h"
#include "core/register/WarpedRegion.h"
#include "tests/core/export/ExportFixture.h"

using namespace wsi;
using wsi::testing::ExportFixture;
namespace fs = std::filesystem;

namespace {

class ElastixExportTest : public ExportFixture {};

std::vector<double> numbers(const std::string& text, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\\(" + key + " ([^)]*)\\)"))) return {};
  std::istringstream s(m[1].str());
  std::vector<double> v;
  for (double x; s >> x;) v.push_back(x);
  return v;
}

// A grey image as MetaImage with the physical spacing of the elastix export (origin 0).
// A level image sampled every `ds` level-0 px: pixel (0, 0) is centred on level-0 (ds − 1)/2.
void writeMhd(const std::string& base, const cv::Mat& grey, double ds, double unit) {
  std::ofstream h(base + ".mhd");
  const double origin = 0.5 * (ds - 1) * unit;
  h << "ObjectType = Image\nNDims = 2\nDimSize = " << grey.cols << ' ' << grey.rows
    << "\nElementType = MET_UCHAR\nElementSpacing = " << ds * unit << ' ' << ds * unit << "\nOffset = " << origin << ' '
    << origin << "\nElementDataFile = " << fs::path(base).filename().string() << ".raw\n";
  std::ofstream raw(base + ".raw", std::ios::binary);
  for (int r = 0; r < grey.rows; ++r) raw.write(reinterpret_cast<const char*>(grey.ptr(r)), grey.cols);
}

cv::Mat readRaw(const std::string& path, cv::Size size) {
  cv::Mat m(size, CV_8UC1);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(m.data), std::streamsize(m.total()));
  return in ? m : cv::Mat();
}

cv::Mat grey(const cv::Mat& rgb) {
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  return g;
}

}  // namespace

TEST(ElastixParameters, InvertOurMatrixAroundTheGridCentre) {
  const Transform t = rigidAbout(0.3, 500, 400, 12, -7);
  ElastixGrid grid{cv::Rect2d(100, 200, 400, 300), 2, {0.5, 0.5}, {0.25, 0.25}};
  const std::string text = elastixParameters(t, grid);
  const auto p = numbers(text, "TransformParameters"), c = numbers(text, "CenterOfRotationPoint");
  ASSERT_EQ(p.size(), 6u);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(numbers(text, "Size"), (std::vector<double>{200, 150}));
  EXPECT_EQ(numbers(text, "Spacing"), (std::vector<double>{1, 1}));
  // The centre of output pixel (0, 0): level-0 (100, 200) + (ds − 1)/2, times 0.5 units per px.
  EXPECT_EQ(numbers(text, "Origin"), (std::vector<double>{50.25, 100.25}));
  // A fixed physical point q maps to the moving physical point of its slice pixel: q -> T⁻¹(q/0.5)·0.25.
  const cv::Point2d q(123, 165);
  const cv::Point2d moving(p[0] * (q.x - c[0]) + p[1] * (q.y - c[1]) + p[4] + c[0],
                           p[2] * (q.x - c[0]) + p[3] * (q.y - c[1]) + p[5] + c[1]);
  const cv::Point2d expected = apply(Transform(t.inverse()), cv::Point2d(q.x / 0.5, q.y / 0.5)) * 0.25;
  EXPECT_NEAR(moving.x, expected.x, 1e-9);
  EXPECT_NEAR(moving.y, expected.y, 1e-9);
}

// Our own warp of a whole pyramid level: output pixel u -> reference level-0 u·ds -> slice level-0 ->
// level pixel /ds (the mapping the export describes), bilinear, white outside.
cv::Mat directWarp(const cv::Mat& level, const Transform& toRef, double ds, cv::Size size) {
  const Transform s = pixelScale(ds);
  cv::Mat out;
  cv::warpAffine(level, out, toCvAffine(Transform(s.inverse() * toRef.inverse() * s)), size,
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(255));
  return out;
}

double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

// transformix applies our exported transform to a slice like our own warp does.
TEST_F(ElastixExportTest, TransformixResamplesLikeOurWarp) {
  if (!fs::exists("/usr/bin/transformix")) GTEST_SKIP() << "transformix is not installed (Debian package elastix)";
  const ExportInput in = input();
  for (const std::string unit : {"px", "mm"}) {
    ExportParams p;
    p.kind = ExportKind::Elastix;
    p.downsample = 4;
    p.elastixUnit = enumFromName<ElastixUnit>(unit, "unit");
    const std::string out = outDir("elastix-" + unit);
    const ExportResult r = runExport(in, p, out, Progress::none());
    EXPECT_EQ(r.files.size(), in.transforms.files.size() * (in.transforms.rois.size() + 1));
    const int k = 2;
    const SlidePtr slide = openSlide(in.transforms.files[k]);
    const double f = unit == "mm" ? s_truth.mpp / 1000 : 1.0;
    const cv::Mat moving = grey(slide->readRegionAt(4, {0, 0, 1024, 1024}));
    writeMhd(out + "/moving", moving, 4, f);
    const std::string tp = out + "/TransformParameters.whole." + std::to_string(k) + ".txt";
    ASSERT_TRUE(fs::exists(tp));
    const std::string cmd = "transformix -in '" + out + "/moving.mhd' -tp '" + tp + "' -out '" + out + "' > '" + out +
                            "/transformix.log' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << "/transformix.log";
    const cv::Mat result = readRaw(out + "/result.raw", {256, 256});
    ASSERT_FALSE(result.empty());
    const Transform& t = in.transforms.wholeToRef[k];
    const double d = meanAbsDiff(result, directWarp(moving, t, 4, {256, 256}));
    EXPECT_LT(d, 0.6) << unit;
    // The test can fail: the same warp 2 level-0 px (half an output px) off is clearly worse.
    Transform off = t;
    off(0, 2) += 2;
    EXPECT_GT(meanAbsDiff(result, directWarp(moving, off, 4, {256, 256})), 2 * d) << unit;
    // Our own warp agrees with transformix as closely as the direct warp does.
    EXPECT_LT(meanAbsDiff(result, grey(renderWarped(*slide, t, 4, {0, 0, 1024, 1024}))), 0.8) << unit;
    EXPECT_GT(meanAbsDiff(moving, cv::Mat(moving.size(), CV_8UC1, cv::Scalar(255))), 10) << "tissue in view";
    std::cerr << "transformix vs direct warp: " << d
              << ", vs renderWarped: " << meanAbsDiff(result, grey(renderWarped(*slide, t, 4, {0, 0, 1024, 1024})))
              << " (" << unit << ")\n";
  }
}

// The merged field exported for transformix (displacement image + DeformationFieldTransform)
// resamples a section like our own render through the field; over the ROI box that is the ROI's
// transform, not the whole-tissue one.
TEST_F(ElastixExportTest, TransformixResamplesThroughTheMergedField) {
  if (!fs::exists("/usr/bin/transformix")) GTEST_SKIP() << "transformix is not installed (Debian package elastix)";
  ExportInput in = input();
  const int k = 2;
  const cv::Rect box = in.transforms.rois[0].box0;
  const cv::Point2d c(box.x + box.width / 2.0, box.y + box.height / 2.0);
  // ROI 0 of section 2 found the section 12 px further right and 1.5° turned: the field must follow it.
  in.transforms.finalToRef[0][k] = compose(rigidAbout(0.026, c.x, c.y, 12, -6), in.transforms.wholeToRef[k]);
  // The other ROIs' boxes overlap this one (where the field blends them); flagged here, they do not pull.
  const size_t n = in.transforms.files.size();
  in.transforms.roiOk.assign(in.transforms.rois.size(), std::vector<bool>(n, true));
  in.transforms.roiConfidence.assign(in.transforms.rois.size(), std::vector<double>(n, 1.0));
  for (size_t r = 1; r < in.transforms.rois.size(); ++r) in.transforms.roiOk[r][k] = false;
  ExportParams p;
  p.kind = ExportKind::Field;
  p.downsample = 4;
  p.fieldParams.gridStepPx = 16;
  const std::string out = outDir("field");
  const ExportResult r = runExport(in, p, out, Progress::none());
  EXPECT_EQ(r.files.size(), in.transforms.files.size() * 3 + 1) << "per section .raw, .mhd, .txt; field.json";
  const Json summary = readJsonFile(out + "/field.json");
  EXPECT_EQ(summary.at("sections").at(k).at("pulls"), Json::array({in.transforms.rois[0].name}));
  EXPECT_EQ(summary.at("sections").at(1).at("pulls").size(), in.transforms.rois.size());
  EXPECT_GT(summary.at("sections").at(k).at("min_jacobian").get<double>(), 0.5);
  const SlidePtr slide = openSlide(in.transforms.files[k]);
  const cv::Mat moving = grey(slide->readRegionAt(4, {0, 0, 1024, 1024}));
  writeMhd(out + "/moving", moving, 4, 1.0);
  const std::string cmd = "transformix -in '" + out + "/moving.mhd' -tp '" + out + "/TransformParameters.field." +
                          std::to_string(k) + ".txt' -out '" + out + "' > '" + out + "/transformix.log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << "/transformix.log";
  const cv::Mat result = readRaw(out + "/result.raw", {256, 256});
  ASSERT_FALSE(result.empty());
  const SectionField field = mergedField(in.transforms, k, slide->levelSize(0), p.fieldParams);
  const cv::Mat ours = grey(renderThroughField(*slide, field, 4, {0, 0, 1024, 1024}));
  const cv::Mat whole = grey(renderWarped(*slide, in.transforms.wholeToRef[k], 4, {0, 0, 1024, 1024}));
  const cv::Rect b4(box.x / 4, box.y / 4, box.width / 4, box.height / 4);
  const double toOurs = meanAbsDiff(result(b4), ours(b4)), toWhole = meanAbsDiff(result(b4), whole(b4));
  std::cerr << "transformix through the field vs our render in the box: " << toOurs << ", vs whole-tissue: " << toWhole
            << "; whole image vs ours: " << meanAbsDiff(result, ours) << "\n";
  EXPECT_LT(toOurs, 0.8);
  EXPECT_GT(toWhole, 4 * toOurs) << "the field must differ from the whole-tissue warp in the box";
  EXPECT_LT(meanAbsDiff(result, ours), 0.8);
  // Our render through the field equals the ROI's own warp over the box.
  const cv::Mat roiWarp = grey(renderWarped(*slide, in.transforms.finalToRef[0][k], 4, {0, 0, 1024, 1024}));
  EXPECT_LT(meanAbsDiff(ours(b4), roiWarp(b4)), 0.5);
}
