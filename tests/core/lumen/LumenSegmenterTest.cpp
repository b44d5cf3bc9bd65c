#include "core/lumen/LumenSegmenter.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/metrics/Dice.h"
#include "tests/core/lumen/LumenTestUtil.h"

namespace wsi {
namespace {

struct Scores {
  std::vector<double> own, merged;
};

// Segments every truth vessel of the tiny stack with the true transforms (reference = section 0).
Scores segmentTiny(double downsample) {
  const GroundTruth truth = readGroundTruth(test::tinyStackDir());
  Scores s;
  for (size_t v = 0; v < truth.vessels.size(); ++v) {
    RoiFrame f = test::truthFrame(truth, int(v), 0, downsample);
    f.sizes0.assign(f.files.size(), cv::Size(1024, 1024));
    const LumenStack lumen = segmentLumen(f, LumenParams{}, Progress::none());
    const RegisteredMasks& masks = lumen.masks;
    const std::vector<LumenSectionReport>& notes = lumen.reports;
    for (size_t k = 0; k < masks.sections.size(); ++k) {
      const cv::Mat own = test::truthMask(truth, f, k, f.roi.name, false);
      const cv::Mat merged = test::truthMask(truth, f, k, f.roi.name, true);
      if (own.empty()) continue;
      s.own.push_back(dice(masks.sections[k], own));
      s.merged.push_back(dice(masks.sections[k], merged));
      std::cout << "[ measured ] " << f.roi.name << " section " << k + 1 << ": dice own " << s.own.back()
                << ", merged lumen " << s.merged.back() << " (" << notes[k].text() << ")\n";
    }
  }
  return s;
}

TEST(LumenSegmenter, TinyStackReachesDiceAgainstTheTruthLumen) {
  const Scores s = segmentTiny(1.0);
  ASSERT_FALSE(s.merged.empty());
  const auto [mn, mx] = std::minmax_element(s.merged.begin(), s.merged.end());
  std::cout << "[ measured ] merged-lumen Dice min " << *mn << " median " << median(s.merged) << " max " << *mx << "\n";
  EXPECT_GE(median(s.merged), 0.85);
  EXPECT_GE(*mn, 0.85);
}

// Pink tissue, a darker wall ring, a white lumen with a dark debris blob inside; a second white
// lumen elsewhere that the seed must not pick.
cv::Mat drawnRoi(cv::Mat* truth) {
  cv::Mat rgb(200, 200, CV_8UC3, cv::Scalar(200, 120, 190));
  cv::circle(rgb, {100, 100}, 45, cv::Scalar(150, 60, 120), cv::FILLED);
  cv::circle(rgb, {100, 100}, 35, cv::Scalar(245, 240, 243), cv::FILLED);
  cv::circle(rgb, {110, 95}, 6, cv::Scalar(90, 40, 110), cv::FILLED);
  cv::circle(rgb, {25, 25}, 15, cv::Scalar(250, 250, 250), cv::FILLED);
  *truth = cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::circle(*truth, {100, 100}, 35, cv::Scalar(255), cv::FILLED);
  return rgb;
}

TEST(LumenSegmenter, SectionFromSeedFillsHolesAndIgnoresOtherLumens) {
  cv::Mat truth;
  const cv::Mat rgb = drawnRoi(&truth);
  const SectionLumen r = segmentSection(rgb, {100, 100}, cv::Mat(), LumenParams{});
  EXPECT_EQ(r.report.how, "seed");
  EXPECT_EQ(r.report.status, LumenStatus::Ok) << r.report.text();
  EXPECT_GE(dice(r.mask, truth), 0.97);
  EXPECT_EQ(r.mask.at<uchar>(95, 110), 255);  // the debris blob is a filled hole
  EXPECT_EQ(r.mask.at<uchar>(25, 25), 0);
  // Seeded on the wall (not bright): the nearest component is still the lumen.
  EXPECT_GE(dice(segmentSection(rgb, {100, 142}, cv::Mat(), LumenParams{}).mask, truth), 0.97);
  // A neighbour's lumen overlapping the other bright blob wins over the seed.
  cv::Mat prev = cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::circle(prev, {27, 27}, 14, cv::Scalar(255), cv::FILLED);
  const SectionLumen o = segmentSection(rgb, {100, 100}, prev, LumenParams{});
  EXPECT_EQ(o.report.how, "overlap");
  EXPECT_EQ(o.mask.at<uchar>(25, 25), 255);
  // Nothing paler than its surroundings near the seed: no mask, status none.
  const cv::Mat flat(200, 200, CV_8UC3, cv::Scalar(200, 120, 190));
  const SectionLumen none = segmentSection(flat, {100, 100}, cv::Mat(), LumenParams{});
  EXPECT_TRUE(none.mask.empty());
  EXPECT_EQ(none.report.status, LumenStatus::None);
}

TEST(LumenSegmenter, MasksHaveTheContractSizeWhenTheBoxDoesNotDivide) {
  const GroundTruth truth = readGroundTruth(test::tinyStackDir());
  RoiFrame f = test::truthFrame(truth, 0, 0, 2.0);
  f.roi.box0 = cv::Rect(f.roi.box0.x, f.roi.box0.y, 301, 297);  // 150.5 x 148.5 mask px: cvRound != lround
  const RegisteredMasks m = segmentLumen(f, LumenParams{}, Progress::none()).masks;
  for (const auto& s : m.sections) EXPECT_EQ(s.size(), m.maskSize());
}

TEST(LumenSegmenter, SeedOutsideTheRoiAndBadParamsAreRefused) {
  const GroundTruth truth = readGroundTruth(test::tinyStackDir());
  RoiFrame f = test::truthFrame(truth, 0, 0, 2.0);
  const cv::Rect b = f.roi.box0;
  try {
    segmentLumen(f, LumenParams{}, Progress::none(), cv::Point2d(b.x - 10, b.y));
    FAIL() << "seed outside accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the ROI"), std::string::npos) << e.what();
  }
  RoiFrame broken = f;
  broken.toRef.pop_back();
  EXPECT_THROW(segmentLumen(broken, LumenParams{}, Progress::none()), UsageError);
  LumenParams bad;
  bad.minAreaFraction = 0.6;
  EXPECT_THROW(segmentLumen(f, bad, Progress::none()), UsageError);
  const LumenParams p = Json::parse(R"({"smoothRadiusPx": 4})").get<LumenParams>();
  EXPECT_EQ(p.smoothRadiusPx, 4);
  EXPECT_DOUBLE_EQ(p.scoreSigmaPx, 2.0);
  EXPECT_TRUE(p.validate().empty());
  LumenParams zeroSteps;
  zeroSteps.thresholdSteps = 1;
  EXPECT_FALSE(zeroSteps.validate().empty());
}

// A section drawn as pink tissue with a wall ring and a white lumen at `c`; with `tear`, a white
// tear larger than the lumen reaching the image's corner, opened into the lumen by a channel
// when `joined`.
cv::Mat drawnSection(cv::Point c, bool tear, bool joined) {
  cv::Mat rgb(300, 300, CV_8UC3, cv::Scalar(200, 120, 190));
  cv::circle(rgb, c, 40, cv::Scalar(150, 60, 120), cv::FILLED);
  cv::circle(rgb, c, 30, cv::Scalar(245, 240, 243), cv::FILLED);
  if (tear) {
    cv::circle(rgb, {265, 265}, 75, cv::Scalar(150, 60, 120), cv::FILLED);
    cv::circle(rgb, {265, 265}, 65, cv::Scalar(248, 248, 248), cv::FILLED);
  }
  if (joined) cv::line(rgb, c, {250, 250}, cv::Scalar(245, 240, 243), 16);
  return rgb;
}

TEST(LumenSegmenter, ALeakingSectionIsPassedOverAndTheLumenFollowedAfterIt) {
  // Section 2's wall opens into a tear, so its mask leaks (flagged). Section 3 is whole again, the
  // tear beside it walled off. Seeded from section 2's leak without a prior, section 3 would
  // take the tear (the leak's deepest point lies in it); seeded from section 1, the last `ok`
  // lumen, and with it as the prior, it takes the lumen.
  const std::string dir = std::string(WSI_TEST_TMP_DIR) + "/lumen-leak";
  std::filesystem::create_directories(dir);
  RoiFrame f;
  f.roi = {"v", cv::Rect(0, 0, 300, 300)};
  const cv::Point lumen[] = {{120, 120}, {124, 122}, {128, 124}};
  for (int k = 0; k < 3; ++k) {
    f.files.push_back(dir + "/section-" + std::to_string(k + 1) + ".png");
    cv::Mat bgr;
    cv::cvtColor(drawnSection(lumen[k], k > 0, k == 1), bgr, cv::COLOR_RGB2BGR);
    ASSERT_TRUE(cv::imwrite(f.files.back(), bgr));
    f.toRef.push_back(identity());
    f.sizes0.emplace_back(300, 300);
  }
  const LumenStack s = segmentLumen(f, LumenParams{}, Progress::none());
  ASSERT_EQ(s.reports.size(), 3u);
  EXPECT_EQ(s.reports[0].status, LumenStatus::Ok) << s.reports[0].text();
  EXPECT_EQ(s.reports[1].status, LumenStatus::Flagged) << s.reports[1].text();
  EXPECT_EQ(s.reports[2].status, LumenStatus::Ok) << s.reports[2].text();
  cv::Mat truth = cv::Mat::zeros(300, 300, CV_8UC1);
  cv::circle(truth, lumen[2], 30, cv::Scalar(255), cv::FILLED);
  EXPECT_GE(dice(s.masks.sections[2], truth), 0.95) << s.reports[2].text();
}

}  // namespace
}  // namespace wsi
