#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/io/ImageSource.h"
#include "core/io/PyramidTiffWriter.h"
#include "core/io/SlideFactory.h"
#include "tests/core/io/IoTestUtil.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

TEST(PyramidTiffWriter, OpenSlideReadsBackLevelsPixelsAndMpp) {
  const std::string dir = test::scratchDir("pyramid_readback");
  const std::string path = dir + "/p.tif";
  const cv::Mat img = test::patternImage(1500, 1100);
  PyramidTiffWriter::Options opt;
  opt.mpp = 0.5;
  opt.description = "WSIStack test pyramid";
  writePyramidTiff(path, img, opt);
  EXPECT_FALSE(fs::exists(path + ".part"));

  const SlidePtr s = openSlide(path);
  EXPECT_EQ(s->vendor(), "generic-tiff");
  ASSERT_EQ(s->levelCount(), 4);  // 1500x1100, 750x550, 375x275, 188x138
  EXPECT_EQ(s->levelSize(0), cv::Size(1500, 1100));
  EXPECT_EQ(s->levelSize(1), cv::Size(750, 550));
  EXPECT_EQ(s->levelSize(2), cv::Size(375, 275));
  EXPECT_EQ(s->levelSize(3), cv::Size(188, 138));
  ASSERT_TRUE(s->mppX().has_value());
  EXPECT_NEAR(*s->mppX(), 0.5, 1e-3);
  EXPECT_NEAR(*s->mppY(), 0.5, 1e-3);

  const cv::Rect r0(300, 200, 700, 600);
  EXPECT_LT(test::meanAbsDiff(s->readRegion(0, r0), img(r0)), 4.0);
  cv::Mat quarter;
  cv::resize(img, quarter, cv::Size(375, 275), 0, 0, cv::INTER_AREA);
  const cv::Rect r2(20, 30, 300, 200);
  EXPECT_LT(test::meanAbsDiff(s->readRegion(2, r2), quarter(r2)), 4.0);

  // Partly outside: white there, pixels inside.
  const cv::Mat edge = s->readRegion(1, cv::Rect(700, 500, 100, 100));
  EXPECT_EQ(edge.at<cv::Vec3b>(80, 80), cv::Vec3b(255, 255, 255));
  cv::Mat half;
  cv::resize(img, half, cv::Size(750, 550), 0, 0, cv::INTER_AREA);
  EXPECT_LT(test::meanAbsDiff(edge(cv::Rect(0, 0, 50, 50)), half(cv::Rect(700, 500, 50, 50))), 6.0);
  EXPECT_THROW(s->readRegion(0, cv::Rect(0, 0, 20000, 20000)), UsageError);
  EXPECT_THROW(s->readRegion(4, cv::Rect(0, 0, 10, 10)), UsageError);
}

// The edge tiles are padded with the image's own last row and column, whatever lies beyond it in
// memory: the image here is the top of a buffer whose rows below are red. Taken from the buffer, the
// padding bled into the last visible rows through JPEG's 16-row colour blocks, and in the smaller
// levels (written from a reused band buffer) it was memory never written, so two runs of the
// generator wrote different slides.
TEST(PyramidTiffWriter, EdgeTilesArePaddedWithTheImagesOwnPixels) {
  const std::string dir = test::scratchDir("pyramid_padding");
  const std::string path = dir + "/grey.tif";
  cv::Mat buffer(600, 600, CV_8UC3, cv::Scalar(255, 0, 0));  // RGB red
  cv::Mat grey = buffer(cv::Rect(0, 0, 600, 200));           // 200 rows: one partial tile row
  grey.setTo(cv::Scalar(128, 128, 128));
  const cv::Mat part = grey(cv::Rect(0, 0, 591, 200));  // and a partial tile column
  PyramidTiffWriter::Options opt;
  opt.tileSize = 256;
  writePyramidTiff(path, part, opt);
  const SlidePtr s = openSlide(path);
  ASSERT_EQ(s->levelCount(), 3);  // 591x200, 296x100, 148x50
  for (int level = 0; level < s->levelCount(); ++level) {
    const cv::Mat back = s->readRegion(level, cv::Rect(cv::Point(0, 0), s->levelSize(level)));
    cv::Mat diff;
    cv::absdiff(back, cv::Scalar(128, 128, 128), diff);
    double worst = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
    EXPECT_LE(worst, 4.0) << "level " << level;
  }
}

TEST(PyramidTiffWriter, ConcurrentReadsAgree) {
  const std::string path = test::scratchDir("concurrent") + "/c.tif";
  writePyramidTiff(path, test::patternImage(1024, 1024), {});
  const SlidePtr s = openSlide(path);
  const cv::Rect r(100, 200, 512, 512);
  const cv::Mat expected = s->readRegion(0, r);
  std::vector<std::thread> threads;
  std::atomic<int> mismatches{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 10; ++i) {
        if (test::meanAbsDiff(s->readRegion(0, r), expected) != 0.0) ++mismatches;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(PyramidTiffWriter, BackendsAgreeOnPngAndTiledTiff) {
  const std::string dir = test::scratchDir("backends_agree");
  const cv::Mat img = test::patternImage(900, 700);
  cv::Mat bgr;
  cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
  ASSERT_TRUE(cv::imwrite(dir + "/a.png", bgr));
  writePyramidTiff(dir + "/a.tif", img, {});
  const SlidePtr png = openSlide(dir + "/a.png");
  const SlidePtr tif = openSlide(dir + "/a.tif");
  EXPECT_EQ(png->vendor(), "image");
  EXPECT_EQ(tif->vendor(), "generic-tiff");
  EXPECT_FALSE(tif->mppX().has_value());
  const cv::Rect r(123, 77, 400, 300);
  EXPECT_EQ(png->readRegion(0, r).size(), r.size());
  EXPECT_LT(test::meanAbsDiff(png->readRegion(0, r), tif->readRegion(0, r)), 4.0);
  EXPECT_LT(test::meanAbsDiff(png->readRegionAt(2.5, r), tif->readRegionAt(2.5, r)), 4.0);
}

TEST(PyramidTiffWriter, PartialFileRemovedWithoutFinish) {
  const std::string dir = test::scratchDir("partial");
  const std::string path = dir + "/x.tif";
  {
    PyramidTiffWriter w(path, 600, 600, {});
    w.writeBand(test::patternImage(600, w.bandHeight()));
    EXPECT_TRUE(fs::exists(path + ".part"));
  }
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir));  // temporaries gone too
}

TEST(PyramidTiffWriter, RejectsWrongBands) {
  const std::string dir = test::scratchDir("wrongband");
  PyramidTiffWriter w(dir + "/x.tif", 300, 300, {});
  EXPECT_THROW(w.writeBand(cv::Mat(256, 299, CV_8UC3)), UsageError);
  EXPECT_THROW(w.finish(), UsageError);  // rows missing
}

// Manual benchmark: ./wsistack_core_tests --gtest_also_run_disabled_tests
//   --gtest_filter='*DISABLED_Bench*'  (env WSI_BENCH_SIDE, default 40000; WSI_BENCH_FILE=slide.tif
//   reads 100 random regions from an existing slide instead of writing one)
TEST(PyramidTiffWriter, DISABLED_BenchWriteAndRead) {
  const char* existing = std::getenv("WSI_BENCH_FILE");
  int side = std::getenv("WSI_BENCH_SIDE") ? std::atoi(std::getenv("WSI_BENCH_SIDE")) : 40000;
  const std::string path =
      existing ? existing : test::scratchDir("bench") + "/io_bench_" + std::to_string(side) + ".tif";
  const auto t0 = std::chrono::steady_clock::now();
  if (existing) {
    side = openSlide(path)->levelSize(0).width;
  } else {
    PyramidTiffWriter w(path, side, side, {});
    const cv::Mat tilePattern = test::patternImage(1024, w.bandHeight());
    cv::Mat band(w.bandHeight(), side, CV_8UC3);
    for (int x = 0; x < side; x += 1024) {
      const int cw = std::min(1024, side - x);
      tilePattern(cv::Rect(0, 0, cw, w.bandHeight())).copyTo(band(cv::Rect(x, 0, cw, w.bandHeight())));
    }
    for (int y = 0; y < side; y += w.bandHeight()) {
      const int rows = std::min(w.bandHeight(), side - y);
      w.writeBand(band.rowRange(0, rows));
    }
    w.finish();
  }
  const double writeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SlidePtr s = openSlide(path);
  cv::RNG rng(1);
  std::vector<double> ms;
  for (int i = 0; i < 100; ++i) {
    const cv::Rect r(rng.uniform(0, side - 512), rng.uniform(0, side - 512), 512, 512);
    const auto a = std::chrono::steady_clock::now();
    const cv::Mat m = s->readRegion(0, r);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
    ASSERT_EQ(m.size(), r.size());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("write %dx%d: %.1f s, file %.0f MB, levels %d; read 512x512 level 0: median %.2f ms\n", side, side,
              writeS, double(fs::file_size(path)) / 1e6, s->levelCount(), ms[50]);
  if (!existing) fs::remove(path);
}

}  // namespace
}  // namespace wsi
