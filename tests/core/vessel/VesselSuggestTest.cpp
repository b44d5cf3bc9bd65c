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
#include "core/vessel/VesselSuggest.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct TrueLumen {
  cv::Point2d centre;
  double radius = 0;
};

// Section 1 of a generated one-section stack (written once per seed and vessel count).
std::string generatedSlide(uint64_t seed, int vessels) {
  const fs::path dir =
      fs::path(WSI_TEST_TMP_DIR) / "suggest" / ("demo-" + std::to_string(seed) + "-" + std::to_string(vessels));
  if (!fs::is_regular_file(dir / "ground_truth.json")) {
    SynthParams p = synthPreset("demo");
    p.sections = 1;
    p.seed = seed;
    p.vessels = vessels;
    const fs::path mine = dir.string() + ".tmp" + std::to_string(::getpid());
    fs::remove_all(mine);
    generateStack(p, mine.string(), Progress::none());
    std::error_code ec;
    fs::rename(mine, dir, ec);
    if (ec) fs::remove_all(mine);
  }
  return dir.string();
}

std::vector<TrueLumen> trueLumens(const std::string& dir) {
  std::vector<TrueLumen> out;
  const GroundTruth truth = readGroundTruth(dir);
  for (const auto& v : truth.sections.at(0).vessels) {
    const cv::Mat m = cv::imread(v.maskPath, cv::IMREAD_GRAYSCALE);
    const cv::Moments mo = cv::moments(m, true);
    if (mo.m00 <= 0) continue;
    out.push_back({{v.maskOffset.x + mo.m10 / mo.m00, v.maskOffset.y + mo.m01 / mo.m00}, std::sqrt(mo.m00 / kPi)});
  }
  return out;
}

// One lumen inside the other's circle: the same vessel (the generator's branches share their
// parent's lumen near the branch point, so one suggestion may find two vessels).
bool sameLumen(const VesselSuggestion& s, const TrueLumen& t) {
  return cv::norm(s.centre0 - t.centre) < std::max(s.radiusPx, t.radius);
}

TEST(VesselSuggest, FindsTheGeneratedVessels) {
  int truths = 0, found = 0, suggested = 0, right = 0;
  std::vector<double> seconds;
  for (int vessels : {3, 8})
    for (uint64_t seed : {1, 2, 3}) {
      const std::string dir = generatedSlide(seed, vessels);
      const SlidePtr slide = openSlide(dir + "/section-01.tif");
      const auto t0 = std::chrono::steady_clock::now();
      const SuggestResult r = suggestVessels(*slide, SuggestParams{}, Progress::none());
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      const std::vector<TrueLumen> lumens = trueLumens(dir);
      int f = 0, ok = 0, sought = 0;
      for (const auto& t : lumens)
        if (t.radius >= 10)  // the target: lumens of radius >= 10 px at level 0
          ++sought, f += std::any_of(r.suggestions.begin(), r.suggestions.end(),
                                     [&](const auto& s) { return sameLumen(s, t); });
      for (const auto& s : r.suggestions)
        ok += std::any_of(lumens.begin(), lumens.end(), [&](const auto& t) { return sameLumen(s, t); });
      std::printf("[ suggest ] seed %d, %d vessels: %d of %zu lumens found, %d of %zu suggestions right, %.2f s\n",
                  int(seed), vessels, f, size_t(sought), ok, r.suggestions.size(), seconds.back());
      truths += sought, found += f, suggested += int(r.suggestions.size()), right += ok;
      for (const auto& s : r.suggestions) EXPECT_TRUE((cv::Rect(0, 0, 4096, 4096) & s.box0) == s.box0);
    }
  std::sort(seconds.begin(), seconds.end());
  std::printf("[ suggest ] recall %.3f, precision %.3f, median %.2f s per slide\n", double(found) / truths,
              double(right) / suggested, seconds[seconds.size() / 2]);
  EXPECT_GE(double(found) / truths, 0.9);
  EXPECT_GE(double(right) / suggested, 0.7);
  EXPECT_LE(seconds[seconds.size() / 2], 4.0);  // the target is 2 s; the test machine is shared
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
  EXPECT_EQ(p.validate().size(), 2u);
  const cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar(240, 240, 240));
  EXPECT_THROW(suggestVesselsInImage(rgb, 1, rgb.size(), 10, p, Progress::none()), UsageError);
  const SuggestResult r = suggestVesselsInImage(rgb, 1, rgb.size(), 10, SuggestParams{}, Progress::none());
  EXPECT_TRUE(r.suggestions.empty());  // blank glass: nothing enclosed by tissue
}

}  // namespace
}  // namespace wsi
