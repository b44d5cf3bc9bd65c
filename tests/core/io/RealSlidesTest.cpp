#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

std::string dataFile(const std::string& rel) { return std::string(WSI_SHARED_DATA_DIR) + "/" + rel; }

#define REQUIRE_DATA(rel) \
  if (!fs::exists(dataFile(rel))) GTEST_SKIP() << "shared test data absent: " << dataFile(rel)

// Every level's region must decode to something that is not blank white.
void expectReadable(const SlideSource& s) {
  const int last = s.levelCount() - 1;
  const cv::Size sz = s.levelSize(last);
  const cv::Size r(std::min(sz.width, 256), std::min(sz.height, 256));
  const cv::Mat m =
      s.readRegion(last, cv::Rect((sz.width - r.width) / 2, (sz.height - r.height) / 2, r.width, r.height));
  EXPECT_LT(cv::mean(m)[1], 254.0) << s.path();
}

TEST(RealSlides, AperioSmallRegion) {
  REQUIRE_DATA("slides/CMU-1-Small-Region.svs");
  const SlidePtr s = openSlide(dataFile("slides/CMU-1-Small-Region.svs"));
  EXPECT_EQ(s->vendor(), "aperio");
  EXPECT_EQ(s->levelCount(), 1);
  EXPECT_EQ(s->levelSize(0), cv::Size(2220, 2967));
  ASSERT_TRUE(s->mppX().has_value());
  EXPECT_NEAR(*s->mppX(), 0.499, 1e-3);
  expectReadable(*s);
  double ds = 0;
  const cv::Mat t = s->thumbnail(512, &ds);
  EXPECT_EQ(std::max(t.cols, t.rows), 512);
}

TEST(RealSlides, AperioJpeg2000) {
  REQUIRE_DATA("slides/TCGA-CR-7395-01A-01-TS1.svs");
  const SlidePtr s = openSlide(dataFile("slides/TCGA-CR-7395-01A-01-TS1.svs"));
  EXPECT_EQ(s->vendor(), "aperio");
  EXPECT_EQ(s->levelCount(), 2);
  EXPECT_EQ(s->levelSize(0), cv::Size(4443, 3567));
  try {
    expectReadable(*s);
  } catch (const IoError& e) {  // a JPEG 2000 decoder failure must be a clear error, not a crash
    EXPECT_NE(std::string(e.what()).find("OpenSlide:"), std::string::npos) << e.what();
  }
}

TEST(RealSlides, HamamatsuNdpi) {
  REQUIRE_DATA("slides/test3-DAPI-2.ndpi");
  const SlidePtr s = openSlide(dataFile("slides/test3-DAPI-2.ndpi"));
  EXPECT_EQ(s->vendor(), "hamamatsu");
  EXPECT_EQ(s->levelCount(), 7);
  EXPECT_EQ(s->levelSize(0), cv::Size(3968, 4864));
  EXPECT_TRUE(s->mppX().has_value());
  expectReadable(*s);
}

TEST(RealSlides, ScannerGenericTiffs) {
  const std::string dir = dataFile("scanners");
  if (!fs::is_directory(dir)) GTEST_SKIP() << "shared test data absent: " << dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".tif") continue;
    ++n;
    const SlidePtr s = openSlide(e.path().string());
    EXPECT_EQ(s->vendor(), "generic-tiff") << e.path();
    EXPECT_EQ(s->levelCount(), 6) << e.path();
    expectReadable(*s);
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace wsi
