#include "core/lumen/LumenDice.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/lumen/MaskFolder.h"

namespace wsi {
namespace {
namespace fs = std::filesystem;

cv::Mat square(int x) {
  cv::Mat m = cv::Mat::zeros(40, 40, CV_8UC1);
  m(cv::Rect(x, 10, 10, 10)).setTo(255);
  return m;
}

RegisteredMasks fourSections() {
  RegisteredMasks m;
  m.roiName = "v,1";  // a comma: the CSV must quote it
  m.box0 = cv::Rect(100, 200, 80, 80);
  m.downsample = 2;
  m.mppX = m.mppY = 0.5;
  // 1-2 identical, 2-3 shifted by half (Dice 0.5), 3-4 the fourth has no mask.
  m.sections = {square(5), square(5), square(10), cv::Mat()};
  return m;
}

TEST(LumenDice, ConsecutivePairsMeanAndStd) {
  const RoiDice d = consecutiveDice(fourSections());
  ASSERT_EQ(d.pairDice.size(), 3u);
  EXPECT_DOUBLE_EQ(d.pairDice[0], 1.0);
  EXPECT_DOUBLE_EQ(d.pairDice[1], 0.5);
  EXPECT_TRUE(std::isnan(d.pairDice[2]));
  EXPECT_EQ(d.stats.count, 2);
  EXPECT_DOUBLE_EQ(d.stats.mean, 0.75);
  EXPECT_DOUBLE_EQ(d.stats.std, 0.25);
}

TEST(LumenDice, CsvAndJsonWriters) {
  const std::vector<RoiDice> d = {consecutiveDice(fourSections())};
  const std::string csv = diceToCsv(d);
  EXPECT_NE(csv.find("roi,pair,section_a,section_b,dice\n\"v,1\",1,1,2,1\n\"v,1\",2,2,3,0.5\n\"v,1\",3,3,4,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\"v,1\",mean,,,0.75\n\"v,1\",std,,,0.25\n"), std::string::npos) << csv;
  const Json j = diceToJson(d);
  EXPECT_EQ(j["rois"][0]["roi"], "v,1");
  EXPECT_TRUE(j["rois"][0]["pairs"][2]["dice"].is_null());
  EXPECT_DOUBLE_EQ(j["rois"][0]["mean"].get<double>(), 0.75);
  const fs::path dir = fs::path(WSI_TEST_TMP_DIR) / "lumen" / "dice";
  fs::remove_all(dir);
  writeDice(dir.string(), d);
  EXPECT_EQ(readJsonFile((dir / "dice.json").string()), j);
  EXPECT_TRUE(fs::is_regular_file(dir / "dice.csv"));
}

TEST(MaskFolder, RoundTripKeepsFrameAndPixels) {
  const RegisteredMasks m = fourSections();
  const fs::path dir = fs::path(WSI_TEST_TMP_DIR) / "lumen" / "folder";
  fs::remove_all(dir);
  writeMaskFolder(dir.string(), m, {"a.tif", "b.tif", "c.tif", "d.tif"});
  EXPECT_FALSE(fs::exists(dir / "section-04.png"));
  const RegisteredMasks back = readMaskFolder(dir.string());
  EXPECT_EQ(back.roiName, m.roiName);
  EXPECT_EQ(back.box0, m.box0);
  EXPECT_DOUBLE_EQ(back.downsample, 2);
  EXPECT_DOUBLE_EQ(back.mppY, 0.5);
  ASSERT_EQ(back.sections.size(), 4u);
  EXPECT_TRUE(back.sections[3].empty());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(cv::norm(back.sections[k], m.sections[k], cv::NORM_INF), 0) << k;
  cv::imwrite((dir / "section-02.png").string(), cv::Mat::zeros(5, 5, CV_8UC1));
  try {
    readMaskFolder(dir.string());
    FAIL() << "wrong-size section accepted";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), (dir / "section-02.png").string());
  }
  EXPECT_THROW(readMaskFolder((dir / "none").string()), IoError);
}

TEST(MaskFolder, SegmentationReportsGoIntoMasksJson) {
  const RegisteredMasks m = fourSections();
  std::vector<LumenSectionReport> reports(4);
  for (auto& r : reports) r.status = LumenStatus::Ok, r.how = "overlap", r.shape = {100, 0.95, 0, 1};
  reports[2].shape.area = 400;  // 4 x its neighbours'
  reports[3] = {};
  reports[3].how = "no region paler than its surroundings near the seed";
  flagSections(reports, FlagLimits{});
  const fs::path dir = fs::path(WSI_TEST_TMP_DIR) / "lumen" / "folder-reports";
  fs::remove_all(dir);
  writeMaskFolder(dir.string(), m, {}, reports);
  const Json j = readJsonFile((dir / "masks.json").string());
  EXPECT_EQ(j["sections"][0]["lumen"]["status"], "ok");
  EXPECT_EQ(j["sections"][2]["lumen"]["status"], "flagged");
  EXPECT_EQ(j["sections"][2]["lumen"]["flags"][0], "area 4.00 x its neighbours'");
  EXPECT_EQ(j["sections"][3]["lumen"]["status"], "none");
  EXPECT_FALSE(j["sections"][3]["lumen"].contains("area_px"));
  EXPECT_EQ(readMaskFolder(dir.string()).sections.size(), 4u);  // the reader does not mind the extra keys
}

}  // namespace
}  // namespace wsi
