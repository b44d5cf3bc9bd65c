// Direct JPEG tile reads (JpegTiffTiles inside OpenSlideSource) give OpenSlide's own pixels, at
// every level, for rects across tile borders, the slide's edges and outside; a damaged tile falls
// back to OpenSlide, which reports it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/core.hpp>

#include "core/common/Error.h"
#include "core/io/JpegTiffTiles.h"
#include "core/io/OpenSlideSource.h"
#include "core/io/PyramidTiffWriter.h"
#include "tests/core/io/IoTestUtil.h"

namespace wsi {
namespace {

double maxAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double m = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &m);
  return m;
}

TEST(JpegTiffTiles, SamePixelsAsOpenSlideAtEveryLevel) {
  const std::string path = test::scratchDir("jpeg_tiles") + "/p.tif";
  writePyramidTiff(path, test::patternImage(1500, 1100), {});  // 4 levels, edge tiles partial
  const OpenSlideSource direct(path, true), viaOpenSlide(path, false);
  ASSERT_TRUE(JpegTiffTiles::open(path, {SlideLevel{1500, 1100, 1.0}}));
  std::mt19937 rng(3);
  for (int level = 0; level < direct.levelCount(); ++level) {
    const cv::Size s = direct.levelSize(level);
    for (int k = 0; k < 12; ++k) {
      const int w = 1 + int(rng() % 600), h = 1 + int(rng() % 400);
      const int x = int(rng() % unsigned(s.width + 100)) - 50, y = int(rng() % unsigned(s.height + 100)) - 50;
      const cv::Rect r(x, y, w, h);
      const cv::Mat a = direct.readRegion(level, r), b = viaOpenSlide.readRegion(level, r);
      ASSERT_EQ(a.size(), r.size());
      // Where the downsample is not an integer OpenSlide reads from a rounded level-0 position
      // and resamples by a fraction of a pixel; the direct read is the level's own pixels.
      const double ds = direct.level(level).downsample;
      EXPECT_LE(maxAbsDiff(a, b), ds == std::round(ds) ? 0.0 : 4.0)
          << "level " << level << " rect " << x << "," << y << " " << w << "x" << h;
    }
  }
}

TEST(JpegTiffTiles, NotATiffGivesNoReader) {
  const std::string path = test::scratchDir("jpeg_tiles_none") + "/x.tif";
  std::ofstream(path) << "not a tiff";
  EXPECT_FALSE(JpegTiffTiles::open(path, {SlideLevel{10, 10, 1.0}}));
}

TEST(JpegTiffTiles, DamagedTileFallsBackToOpenSlidesError) {
  const std::string path = test::scratchDir("jpeg_tiles_bad") + "/p.tif";
  writePyramidTiff(path, test::patternImage(1024, 1024), {});
  {
    // Overwrite the middle of the file (tile data of level 0) with zeros.
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(std::filesystem::file_size(path) / 3));
    const std::string zeros(20000, '\0');
    f.write(zeros.data(), std::streamsize(zeros.size()));
  }
  int damaged = 0;
  for (int ty = 0; ty < 4; ++ty) {
    for (int tx = 0; tx < 4; ++tx) {
      const cv::Rect r(tx * 256, ty * 256, 256, 256);
      std::string e1, e2;
      cv::Mat a, b;
      // A fresh source per tile: OpenSlide's errors are sticky for the handle.
      const OpenSlideSource direct(path, true), viaOpenSlide(path, false);
      try {
        a = direct.readRegion(0, r);
      } catch (const IoError& e) {
        e1 = e.what();
      }
      try {
        b = viaOpenSlide.readRegion(0, r);
      } catch (const IoError& e) {
        e2 = e.what();
      }
      EXPECT_EQ(e1.empty(), e2.empty()) << tx << "," << ty << ": [" << e1 << "] vs [" << e2 << "]";
      if (!e2.empty()) ++damaged;
      if (e1.empty() && e2.empty()) {
        EXPECT_LE(maxAbsDiff(a, b), 0.0) << tx << "," << ty;
      }
    }
  }
  EXPECT_GT(damaged, 0);  // the damage hit tiles of level 0
}

}  // namespace
}  // namespace wsi
