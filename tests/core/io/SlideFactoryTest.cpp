#include <gtest/gtest.h>

#include <tiffio.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/io/PyramidTiffWriter.h"
#include "core/io/SlideFactory.h"
#include "tests/core/io/IoTestUtil.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

// The IoError message of openSlide(path), or "" when it opened.
std::string openError(const std::string& path) {
  try {
    openSlide(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return {};
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A TIFF header claiming side x side px, with no pixel data (one strip, or 64k tiles).
void writeHugeTiffHeader(const std::string& path, uint32_t side, bool tiled) {
  TIFF* tif = TIFFOpen(path.c_str(), "w");
  ASSERT_NE(tif, nullptr);
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, side);
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, side);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 3);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  if (tiled) {
    TIFFSetField(tif, TIFFTAG_TILEWIDTH, 65536u);
    TIFFSetField(tif, TIFFTAG_TILELENGTH, 65536u);
  } else {
    TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, side);
  }
  const char junk[16] = {};  // one tiny chunk so the directory has its offsets; the rest is missing
  if (tiled) {
    TIFFWriteRawTile(tif, 0, const_cast<char*>(junk), sizeof junk);
  } else {
    TIFFWriteRawStrip(tif, 0, const_cast<char*>(junk), sizeof junk);
  }
  TIFFWriteDirectory(tif);
  TIFFClose(tif);
}

TEST(SlideFactory, PlainImagesOpenAsRgb) {
  const std::string dir = test::scratchDir("plain");
  cv::Mat bgr(300, 520, CV_8UC3, cv::Scalar(0, 0, 255));  // pure red in OpenCV's BGR order
  for (const char* ext : {"png", "jpg", "bmp", "tif"}) {
    const std::string p = dir + "/red." + ext;
    ASSERT_TRUE(cv::imwrite(p, bgr)) << p;
    const SlidePtr s = openSlide(p);
    EXPECT_EQ(s->vendor(), "image") << p;
    EXPECT_EQ(s->levelSize(0), cv::Size(520, 300)) << p;
    EXPECT_EQ(s->levelCount(), 3) << p;  // 520x300, 260x150, 130x75
    const cv::Vec3b px = s->readRegion(1, cv::Rect(10, 10, 20, 20)).at<cv::Vec3b>(5, 5);
    EXPECT_GT(px[0], 240) << p;
    EXPECT_LT(px[2], 15) << p;
  }
}

TEST(SlideFactory, MissingPath) {
  const std::string p = test::scratchDir("missing") + "/nothere.svs";
  const std::string e = openError(p);
  EXPECT_NE(e.find("nothere.svs"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST(SlideFactory, Directory) {
  const std::string d = test::scratchDir("adir.svs");
  const std::string e = openError(d);
  EXPECT_NE(e.find("adir.svs"), std::string::npos) << e;
  EXPECT_NE(e.find("directory"), std::string::npos) << e;
}

TEST(SlideFactory, EmptyFile) {
  const std::string p = test::scratchDir("empty") + "/empty.svs";
  writeText(p, "");
  const std::string e = openError(p);
  EXPECT_NE(e.find("empty.svs"), std::string::npos) << e;
  EXPECT_NE(e.find("empty (0 bytes)"), std::string::npos) << e;
}

TEST(SlideFactory, TextRenamedSvs) {
  const std::string p = test::scratchDir("text") + "/notes.svs";
  writeText(p, "this is not a slide, just some notes\n");
  const std::string e = openError(p);
  EXPECT_NE(e.find("notes.svs"), std::string::npos) << e;
  EXPECT_NE(e.find("not a slide or image (unrecognised format)"), std::string::npos) << e;
}

TEST(SlideFactory, TruncatedTiff) {
  const std::string dir = test::scratchDir("truncated");
  const std::string p = dir + "/cut.tif";
  writePyramidTiff(p, test::patternImage(1200, 900), {});
  ASSERT_NO_THROW(openSlide(p));
  fs::resize_file(p, fs::file_size(p) / 2);
  const std::string e = openError(p);
  EXPECT_NE(e.find("cut.tif"), std::string::npos) << e;
  EXPECT_TRUE(e.find("truncated") != std::string::npos || e.find("OpenSlide:") != std::string::npos) << e;
}

TEST(SlideFactory, CorruptTileDataIsAReadError) {
  const std::string p = test::scratchDir("corrupt") + "/zeros.tif";
  writePyramidTiff(p, test::patternImage(1200, 900), {});
  const auto size = fs::file_size(p);
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(size / 10));
    const std::string zeros(size / 5, '\0');  // level-0 tiles; the directories at the end stay intact
    f.write(zeros.data(), std::streamsize(zeros.size()));
  }
  const SlidePtr s = openSlide(p);
  try {
    s->readRegion(0, cv::Rect(0, 0, 1200, 900));
    FAIL() << "corrupt tiles decoded without error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("zeros.tif: OpenSlide:"), std::string::npos) << e.what();
  }
}

TEST(SlideFactory, TruncatedPng) {
  const std::string dir = test::scratchDir("truncated_png");
  const std::string p = dir + "/cut.png";
  ASSERT_TRUE(cv::imwrite(p, test::patternImage(400, 300)));
  fs::resize_file(p, fs::file_size(p) / 2);
  const std::string e = openError(p);
  EXPECT_NE(e.find("cut.png"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot decode png image"), std::string::npos) << e;
}

TEST(SlideFactory, HugeClaimedStrippedTiff) {
  const std::string p = test::scratchDir("huge") + "/huge.tif";
  writeHugeTiffHeader(p, 1000000, false);
  const std::string e = openError(p);
  EXPECT_NE(e.find("huge.tif"), std::string::npos) << e;
  EXPECT_NE(e.find("claimed size 1000000 x 1000000 px is too large"), std::string::npos) << e;
}

TEST(SlideFactory, HugeClaimedTiledTiff) {
  const std::string p = test::scratchDir("huge_tiled") + "/huge_tiled.tif";
  writeHugeTiffHeader(p, 1000000, true);
  const std::string e = openError(p);
  EXPECT_NE(e.find("huge_tiled.tif"), std::string::npos) << e;
  EXPECT_NE(e.find("claimed size 1000000 x 1000000 px is too large"), std::string::npos) << e;
}

TEST(SlideFactory, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions are not enforced";
  const std::string p = test::scratchDir("noperm") + "/locked.png";
  writeText(p, "x");
  fs::permissions(p, fs::perms::none);
  const std::string e = openError(p);
  fs::permissions(p, fs::perms::owner_all);
  EXPECT_NE(e.find("locked.png"), std::string::npos) << e;
  EXPECT_NE(e.find("ermission denied"), std::string::npos) << e;
}

}  // namespace
}  // namespace wsi
