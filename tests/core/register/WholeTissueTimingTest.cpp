// Timings of the whole-tissue stages, run by hand:
//   wsistack_core_tests --gtest_also_run_disabled_tests --gtest_filter='*WholeTissueTiming*'
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "core/register/WholeTissue.h"
#include "tests/core/preprocess/SyntheticTissue.h"

namespace wsi {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median wall time in ms; the median process CPU time goes to `cpuMs` (the machine is shared).
template <class F>
double medianMs(int reps, F&& f, double* cpuMs) {
  std::vector<double> t, c;
  for (int i = 0; i < reps; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    c.push_back(1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  *cpuMs = median(c);
  return median(t);
}

void timeAt(int side, const std::string& method, int coarseMaxSide = 192, int refineMaxSide = 512) {
  const double k = side / 512.0;
  const cv::Size size(side, side * 7 / 8);
  cv::Mat fixed = test::drawTissue(size, {size.width / 2.0, size.height / 2.0}, 120 * k, 11);
  cv::Mat moving = test::warpRgb(fixed, rigidAbout(2.1, size.width / 2.0, size.height / 2.0, 40 * k, -30 * k), size);
  test::addNoise(fixed, 8, 1);
  test::addNoise(moving, 8, 2);
  WholeTissueParams params;
  params.analysisMaxSide = side;
  params.segment.method = enumFromName<SegmentMethod>(method, "method");
  params.search.coarseMaxSide = coarseMaxSide;
  params.search.refineMaxSide = refineMaxSide;
  const double ds = 16384.0 / side;
  const cv::Size l0(16384, 16384 * 7 / 8);
  double cpuPre = 0, cpuPrep = 0, cpuAlign = 0;
  const double pre = medianMs(
      5, [&] { preprocessTissue(fixed, params.preprocess); }, &cpuPre);
  PreparedSlice f, m;
  const double prep = medianMs(
      5, [&] { f = prepareImage(fixed, ds, l0, params, Progress::none()); }, &cpuPrep);
  m = prepareImage(moving, ds, l0, params, Progress::none());
  WholeTissueResult r;
  const double align = medianMs(
      5, [&] { r = alignWholeTissue(f, m, params, Progress::none()); }, &cpuAlign);
  std::printf(
      "  %4d px %-12s coarse %d refine %d wall (cpu) ms: preprocess %5.1f (%5.1f), preprocess+segment %5.1f (%5.1f), "
      "align %5.1f (%5.1f); angle %.2f deg\n",
      side, method.c_str(), coarseMaxSide, refineMaxSide, pre, cpuPre, prep, cpuPrep, align, cpuAlign, r.angleDeg);
  EXPECT_EQ(r.status, StageStatus::Ok);
}

TEST(WholeTissueTiming, DISABLED_MedianTimes) {
  std::printf("  OpenCV threads: %d\n", cv::getNumThreads());
  for (int side : {512, 1024})
    for (const char* method : {"mumford-shah", "kmeans"}) timeAt(side, method);
  timeAt(512, "mumford-shah", 192, 192);  // the cost of the coarse stage alone
  timeAt(512, "mumford-shah", 128, 512);
  timeAt(512, "mumford-shah", 128, 384);
}

}  // namespace
}  // namespace wsi
