#include "core/lumen/MaskImport.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/metrics/Dice.h"
#include "tests/core/lumen/LumenTestUtil.h"

namespace wsi {
namespace {
namespace fs = std::filesystem;

struct ImportFixture : ::testing::Test {
  GroundTruth truth = readGroundTruth(test::tinyStackDir());
  RoiFrame frame = [this] {
    RoiFrame f = test::truthFrame(truth, 0, 0, 2.0);
    f.sizes0.assign(f.files.size(), cv::Size(1024, 1024));
    return f;
  }();

  std::string dir(const std::string& name) {
    const fs::path d = fs::path(WSI_TEST_TMP_DIR) / "lumen" / "import" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d.string();
  }
  // Vessel v1's truth lumen of section k as a full-slide mask at `side` px.
  cv::Mat fullSlideMask(size_t k, int side) {
    const TruthVesselSection* v = truth.sections[k].vessel("v1");
    cv::Mat full = cv::Mat::zeros(1024, 1024, CV_8UC1);
    const cv::Mat m = cv::imread(v->maskPath, cv::IMREAD_GRAYSCALE);
    m.copyTo(full(cv::Rect(v->maskOffset, m.size())));
    cv::Mat out;
    cv::resize(full, out, cv::Size(side, side), 0, 0, cv::INTER_AREA);
    return out >= 128;
  }
  std::string stem(size_t k) { return fs::path(frame.files[k]).stem().string(); }
};

TEST_F(ImportFixture, FullSlideMasksAtAnyLevelLandInTheRegisteredFrame) {
  for (int side : {1024, 512}) {
    const std::string d = dir("full" + std::to_string(side));
    for (size_t k = 0; k < frame.files.size(); ++k)
      cv::imwrite(d + "/" + stem(k) + "_mask.png", fullSlideMask(k, side));
    MaskImportReport report = matchMaskFiles(frame.files, d, MaskImportParams{});
    EXPECT_EQ(report.matched(), int(frame.files.size())) << report.text();
    const RegisteredMasks masks = importMasks(frame, report, MaskImportParams{});
    ASSERT_EQ(masks.sections.size(), frame.files.size());
    for (size_t k = 0; k < frame.files.size(); ++k) {
      ASSERT_EQ(masks.sections[k].size(), masks.maskSize());
      const double d2 = dice(masks.sections[k], test::truthMask(truth, frame, k, "v1", false));
      EXPECT_GE(d2, side == 1024 ? 0.98 : 0.93) << "side " << side << " section " << k + 1;
    }
  }
}

TEST_F(ImportFixture, ReportsWhatMatchedByPatternAndByOrder) {
  const std::string d = dir("report");
  cv::imwrite(d + "/" + stem(0) + "_mask.png", fullSlideMask(0, 256));
  cv::imwrite(d + "/" + stem(2) + "_mask.png", fullSlideMask(2, 256));
  cv::imwrite(d + "/stray.png", fullSlideMask(1, 256));
  MaskImportReport r = matchMaskFiles(frame.files, d, MaskImportParams{});
  EXPECT_EQ(r.matched(), 2);
  EXPECT_EQ(r.sections[1].note, "no file " + stem(1) + "_mask.png");
  ASSERT_EQ(r.unusedFiles.size(), 1u);
  EXPECT_NE(r.text().find("unused: stray.png"), std::string::npos) << r.text();
  const RegisteredMasks masks = importMasks(frame, r, MaskImportParams{});
  EXPECT_TRUE(masks.sections[1].empty());
  EXPECT_FALSE(masks.sections[2].empty());

  MaskImportParams byIndex;
  byIndex.pattern = "m{index2}.tif";
  const std::string d2 = dir("index");
  for (size_t k = 0; k < frame.files.size(); ++k)
    cv::imwrite(d2 + "/m0" + std::to_string(k + 1) + ".tif", fullSlideMask(k, 256));
  EXPECT_EQ(matchMaskFiles(frame.files, d2, byIndex).matched(), int(frame.files.size()));
  MaskImportParams byOrder;
  byOrder.pattern = "order";
  const MaskImportReport o = matchMaskFiles(frame.files, d, byOrder);
  EXPECT_EQ(o.matched(), 3);
  EXPECT_EQ(fs::path(o.sections[2].maskFile).filename(), "stray.png");  // natural order of the names
}

TEST_F(ImportFixture, RoiLocalMasksAreResizedIntoTheFrame) {
  const std::string d = dir("roi");
  std::vector<cv::Mat> truthMasks;
  for (size_t k = 0; k < frame.files.size(); ++k) {
    truthMasks.push_back(test::truthMask(truth, frame, k, "v1", false));
    cv::Mat big;
    cv::resize(truthMasks.back(), big, truthMasks.back().size() * 2, 0, 0, cv::INTER_NEAREST);
    cv::imwrite(d + "/roi-" + std::to_string(k + 1) + ".png", big);
  }
  MaskImportParams p;
  p.pattern = "roi-{index}.png";
  p.frame = MaskFrame::Roi;
  MaskImportReport r = matchMaskFiles(frame.files, d, p);
  const RegisteredMasks masks = importMasks(frame, r, p);
  for (size_t k = 0; k < frame.files.size(); ++k) EXPECT_GE(dice(masks.sections[k], truthMasks[k]), 0.99);
}

TEST_F(ImportFixture, BadMasksGiveClearErrors) {
  const std::string d = dir("bad");
  cv::imwrite(d + "/" + stem(0) + "_mask.png", cv::Mat::zeros(100, 300, CV_8UC1));  // aspect 3:1
  MaskImportReport r = matchMaskFiles(frame.files, d, MaskImportParams{});
  try {
    importMasks(frame, r, MaskImportParams{});
    FAIL() << "wrong aspect ratio accepted";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), d + "/" + stem(0) + "_mask.png");
    EXPECT_NE(e.reason().find("aspect ratio"), std::string::npos) << e.what();
  }
  cv::imwrite(d + "/" + stem(0) + "_mask.png", cv::Mat::zeros(2048, 2048, CV_8UC1));
  r = matchMaskFiles(frame.files, d, MaskImportParams{});
  EXPECT_THROW(importMasks(frame, r, MaskImportParams{}), IoError);  // larger than the slide
  std::ofstream(d + "/" + stem(0) + "_mask.png") << "not a png";
  r = matchMaskFiles(frame.files, d, MaskImportParams{});
  try {
    importMasks(frame, r, MaskImportParams{});
    FAIL() << "unreadable mask accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read mask image"), std::string::npos) << e.what();
  }
  // An all-zero mask is a warning: an empty lumen, not "no mask".
  cv::imwrite(d + "/" + stem(0) + "_mask.png", cv::Mat::zeros(256, 256, CV_8UC1));
  r = matchMaskFiles(frame.files, d, MaskImportParams{});
  const RegisteredMasks masks = importMasks(frame, r, MaskImportParams{});
  EXPECT_EQ(r.sections[0].note, "empty mask");
  EXPECT_TRUE(r.sections[0].warning);
  ASSERT_FALSE(masks.sections[0].empty());
  EXPECT_EQ(cv::countNonZero(masks.sections[0]), 0);
  EXPECT_THROW(matchMaskFiles(frame.files, d + "/missing", MaskImportParams{}), IoError);
  MaskImportParams fixed;
  fixed.pattern = "mask.png";
  EXPECT_THROW(matchMaskFiles(frame.files, d, fixed), UsageError);
}

TEST_F(ImportFixture, RoiOutsideTheReferenceSlideIsRefused) {
  StackTransforms t;
  t.reference = 0;
  t.files = frame.files;
  t.rois = {{"far", cv::Rect(5000, 5000, 100, 100)}, {"ok", cv::Rect(100, 100, 300, 200)}};
  t.finalToRef = {frame.toRef, frame.toRef};
  try {
    roiFrame(t, 0, 0);
    FAIL() << "ROI outside accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("not inside the reference slide"), std::string::npos) << e.what();
  }
  const RoiFrame ok = roiFrame(t, findRoi(t.rois, "ok"), 0);
  EXPECT_DOUBLE_EQ(ok.downsample, 1.0);
  EXPECT_DOUBLE_EQ(ok.mppX, 0.5);
  EXPECT_EQ(ok.sizes0[2], cv::Size(1024, 1024));
  EXPECT_THROW(findRoi(t.rois, "nope"), UsageError);
}

// A registration reopened from a project holds no level-0 sizes (0x0): the frame reads them from
// the slides, so full-slide masks can be imported into it (they could not: "slide size unknown").
TEST_F(ImportFixture, AReopenedRegistrationGetsItsSlideSizes) {
  StackRegistration reg;
  reg.reference = 0;
  reg.files = frame.files;
  reg.rois = {{"v1", frame.roi.box0}};
  reg.finalToRef = {frame.toRef};
  reg.sizes0.assign(frame.files.size(), cv::Size());
  const RoiFrame f = roiFrame(reg, 0, 2.0);
  for (const cv::Size& s : f.sizes0) EXPECT_EQ(s, cv::Size(1024, 1024));
  const std::string d = dir("reopened");
  for (size_t k = 0; k < frame.files.size(); ++k) cv::imwrite(d + "/" + stem(k) + "_mask.png", fullSlideMask(k, 512));
  MaskImportReport report = matchMaskFiles(f.files, d, MaskImportParams{});
  const RegisteredMasks masks = importMasks(f, report, MaskImportParams{});
  for (size_t k = 0; k < frame.files.size(); ++k)
    EXPECT_GE(dice(masks.sections[k], test::truthMask(truth, f, k, "v1", false)), 0.93) << "section " << k + 1;
}

}  // namespace
}  // namespace wsi
