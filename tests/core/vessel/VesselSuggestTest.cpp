// Vessel suggestion on generated slides (recall and precision against the generator's lumen masks)
// and on the Paknezhad slice (its vessel among the top five).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <unistd.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"
#include "core/vessel/SuggestTruth.h"
#include "core/vessel/VesselSuggest.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

// Section 1 of a generated one-section stack (written once per name).
std::string generatedSlide(const std::string& name, const SynthParams& params) {
  const fs::path dir = fs::path(WSI_TEST_TMP_DIR) / "suggest" / name;
  if (!fs::is_regular_file(dir / "ground_truth.json")) {
    const fs::path mine = dir.string() + ".tmp" + std::to_string(::getpid());
    fs::remove_all(mine);
    generateStack(params, mine.string(), Progress::none());
    std::error_code ec;
    fs::rename(mine, dir, ec);
    if (ec) fs::remove_all(mine);
  }
  return dir.string();
}

std::string demoSlide(uint64_t seed, int vessels) {
  SynthParams p = synthPreset("demo");
  p.sections = 1;
  p.seed = seed;
  p.vessels = vessels;
  return generatedSlide("demo-" + std::to_string(seed) + "-" + std::to_string(vessels), p);
}

struct Pooled {
  int sought = 0, found = 0, soughtWithContent = 0, foundWithContent = 0, suggested = 0, right = 0;
  void add(const SuggestTruthScore& t) {
    sought += t.sought, found += t.found, suggested += int(t.right.size()), right += t.rightCount;
    soughtWithContent += t.soughtWithContent, foundWithContent += t.foundWithContent;
  }
};

// Suggestions on section 1 of `dir`, scored against its lumens of radius >= 10 px at level 0 (the
// target; one suggestion may find two vessels where a branch shares its parent's lumen).
SuggestTruthScore suggestAndScore(const std::string& dir, const SuggestParams& params, double* seconds = nullptr) {
  const SlidePtr slide = openSlide(dir + "/section-01.tif");
  const auto t0 = std::chrono::steady_clock::now();
  const SuggestResult r = suggestVessels(*slide, params, Progress::none());
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& s : r.suggestions) EXPECT_TRUE((cv::Rect(cv::Point(0, 0), slide->levelSize(0)) & s.box0) == s.box0);
  return scoreSuggestions(r, readGroundTruth(dir), 0, 10);
}

TEST(VesselSuggest, FindsTheGeneratedVessels) {
  Pooled all;
  std::vector<double> seconds;
  for (int vessels : {3, 8})
    for (uint64_t seed : {1, 2, 3}) {
      double s = 0;
      const SuggestTruthScore t = suggestAndScore(demoSlide(seed, vessels), SuggestParams{}, &s);
      seconds.push_back(s);
      std::printf("[ suggest ] seed %d, %d vessels: %d of %d lumens found, %d of %zu suggestions right, %.2f s\n",
                  int(seed), vessels, t.found, t.sought, t.rightCount, t.right.size(), s);
      all.add(t);
    }
  std::sort(seconds.begin(), seconds.end());
  std::printf("[ suggest ] recall %.3f, precision %.3f, median %.2f s per slide\n", double(all.found) / all.sought,
              double(all.right) / all.suggested, seconds[seconds.size() / 2]);
  EXPECT_GE(double(all.found) / all.sought, 0.9);
  EXPECT_GE(double(all.right) / all.suggested, 0.7);
  EXPECT_LE(seconds[seconds.size() / 2], 4.0);  // the target is 2 s; the test machine is shared
}

// Lumens full of plasma and red cells are not pale; the wall that encloses them finds them. Every
// lumen of these slides has content, in the CD31 + SMA stain (rings) and in H&E.
TEST(VesselSuggest, FindsLumensFullOfContent) {
  Pooled withWalls, paleOnly;
  for (const std::string stain : {"cd31-sma", "he"})
    for (uint64_t seed : {1, 2, 3}) {
      SynthParams p = synthPreset("demo");
      p.sections = 1, p.seed = seed, p.vessels = 4, p.stains = {stain};
      p.lumenContent = 1, p.lumenContentFill = 0.95;
      const std::string dir = generatedSlide("content-" + stain + "-" + std::to_string(seed), p);
      const SuggestTruthScore t = suggestAndScore(dir, SuggestParams{});
      SuggestParams pale;
      pale.enclosedLevels = 0;
      const SuggestTruthScore u = suggestAndScore(dir, pale);
      std::printf(
          "[ suggest ] %s seed %d: %d of %d lumens with content found (pale regions only: %d), "
          "%d of %zu suggestions right\n",
          stain.c_str(), int(seed), t.foundWithContent, t.soughtWithContent, u.foundWithContent, t.rightCount,
          t.right.size());
      withWalls.add(t), paleOnly.add(u);
    }
  ASSERT_GT(withWalls.soughtWithContent, 0);
  const double recall = double(withWalls.foundWithContent) / withWalls.soughtWithContent;
  std::printf("[ suggest ] lumens with content: recall %.3f (pale regions only %.3f), precision %.3f\n", recall,
              double(paleOnly.foundWithContent) / paleOnly.soughtWithContent,
              double(withWalls.right) / withWalls.suggested);
  EXPECT_GE(recall, 0.9);
  EXPECT_GE(double(withWalls.right) / withWalls.suggested, 0.7);
}

TEST(VesselSuggest, PaknezhadVesselAmongTheTopFive) {
  const std::string file = std::string(WSI_SHARED_DATA_DIR) + "/paknezhad/slice1.png";
  if (!fs::exists(file)) GTEST_SKIP() << "shared test data absent: " << file;
  const SuggestResult r = suggestVessels(*openSlide(file), SuggestParams{}, Progress::none());
  const cv::Rect vessel(580, 700, 180, 200);
  const cv::Point2d centre(vessel.x + vessel.width / 2.0, vessel.y + vessel.height / 2.0);
  int rank = 0;
  for (size_t k = 0; k < r.suggestions.size() && k < 5 && !rank; ++k)
    if (vessel.contains(cv::Point(r.suggestions[k].centre0)) && r.suggestions[k].box0.contains(cv::Point(centre)))
      rank = int(k) + 1;
  std::printf("[ suggest ] Paknezhad slice1: vessel at rank %d of %zu\n", rank, r.suggestions.size());
  EXPECT_GE(rank, 1);
}

TEST(VesselSuggest, BadInputGivesClearErrors) {
  SuggestParams p;
  p.maxCount = 0;
  p.paleFraction = 2;
  p.enclosedLevels = -1;
  EXPECT_EQ(p.validate().size(), 3u);
  const cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar(240, 240, 240));
  EXPECT_THROW(suggestVesselsInImage(rgb, 1, rgb.size(), 10, p, Progress::none()), UsageError);
  const SuggestResult r = suggestVesselsInImage(rgb, 1, rgb.size(), 10, SuggestParams{}, Progress::none());
  EXPECT_TRUE(r.suggestions.empty());  // blank glass: nothing enclosed by tissue
}

}  // namespace
}  // namespace wsi
