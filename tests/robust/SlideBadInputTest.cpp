// Bad slides through the core API (openSlide + small reads): each a clear IoError naming the file
// and the problem, or a slide that opens and reads; never a crash or an unnamed error.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/common/Error.h"
#include "core/io/SlideFactory.h"
#include "core/io/Stack.h"
#include "tests/robust/BadCorpus.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

namespace fs = std::filesystem;

// Opens the slide and reads what a viewer and the registration first read: a 256² corner of
// level 0 and (at most 512²) of the lowest level.
std::string openAndRead(const std::string& path) {
  return outcomeOf([&] {
    const SlidePtr s = openSlide(path);
    const cv::Size s0 = s->levelSize(0);
    cv::Mat a = s->readRegion(0, cv::Rect(0, 0, std::min(256, s0.width), std::min(256, s0.height)));
    const int last = s->levelCount() - 1;
    const cv::Size sl = s->levelSize(last);
    cv::Mat b = s->readRegion(last, cv::Rect(0, 0, std::min(512, sl.width), std::min(512, sl.height)));
    if (a.type() != CV_8UC3 || b.type() != CV_8UC3) throw std::runtime_error("readRegion returned a non-RGB image");
  });
}

struct SlideCase {
  const char* file;      // under slides/
  const char* expected;  // fragment after "<file>: "; nullptr = must open and read
};

// Slides that must give a clear error naming the file.
const SlideCase kErrorCases[] = {
    {"empty.tif", "file is empty (0 bytes)"},
    {"empty.png", "file is empty (0 bytes)"},
    {"truncated-header.tif", "damaged"},
    {"truncated.tif", ""},
    {"bitflip-header.tif", ""},
    {"truncated.png", "cannot decode png image"},
    {"huge-tiled.tif", "claimed size 1000000 x 1000000 px is too large"},
    {"huge-strip.tif", "claimed size 1000000 x 1000000 px is too large for a plain image"},
    {"huge.png", "claimed size 1000000 x 1000000 px is too large"},
    {"nearlimit-tiled.tif", ""},
    {"tile-huge.tif", "TIFF directory 0: claims tiles of 16384 x 16384 px, too large for a slide tile"},
    {"tiles-many.tif", "Invalid TIFF"},  // libtiff refuses the directory (60025 offsets for 3.9e9 tiles)
    {"tilebytes-huge.tif", "TIFF directory 0: tile 0 claims 4294965645 bytes, more than the whole file"},
    {"text.svs", "not a slide or image (unrecognised format)"},
    {"random.ndpi", "not a slide or image (unrecognised format)"},
    {"folder.svs", "is a directory, not a slide file"},
    {"no-such-file.svs", "file not found"},
};

class SlideErrors : public ::testing::TestWithParam<SlideCase> {};

TEST_P(SlideErrors, ClearErrorNamingTheFile) {
  const SlideCase c = GetParam();
  const std::string path = corpusPath(std::string("slides/") + c.file);
  const std::string got = openAndRead(path);
  recordCase(std::string("core openSlide slides/") + c.file, got);
  EXPECT_EQ(got.rfind("IoError: io: " + path + ": ", 0), 0u) << got;
  EXPECT_NE(got.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << got;
}

INSTANTIATE_TEST_SUITE_P(BadInput, SlideErrors, ::testing::ValuesIn(kErrorCases), [](const auto& pi) {
  std::string n = pi.param.file;
  std::replace_if(
      n.begin(), n.end(), [](char ch) { return !std::isalnum(uint8_t(ch)); }, '_');
  return n;
});

// Damaged data past the header: either it still reads (the decoders tolerate it) or a clear error
// naming the file. Recorded as found.
TEST(BadInputSlides, BitFlippedDataReadsOrFailsClearly) {
  for (const char* f : {"bitflip-tiles.tif", "bitflip.png", "bitflip.jpg", "truncated-half.tif"}) {
    const std::string path = corpusPath(std::string("slides/") + f);
    const std::string got = openAndRead(path);
    recordCase(std::string("core openSlide slides/") + f, got);
    EXPECT_TRUE(got == "ok" || got.rfind("IoError: io: " + path + ": ", 0) == 0) << got;
  }
}

// A JPEG cut in half: libjpeg only warns ("Premature end of JPEG file") and OpenCV fills the
// missing half grey, so ImageSource checks that the markers reach the end-of-image marker. The
// complete JPEG beside it still opens.
TEST(BadInputSlides, TruncatedJpegIsAnError) {
  const std::string path = corpusPath("slides/truncated.jpg");
  const std::string got = openAndRead(path);
  recordCase("core openSlide slides/truncated.jpg", got);
  EXPECT_EQ(got, "IoError: io: " + path + ": JPEG data ends before its end-of-image marker (truncated file)");
  EXPECT_EQ(openAndRead(corpusPath("slides/tissue.jpg")), "ok");
}

// Content decides, not the extension: a TIFF named .png and a PNG named .tif open with their size.
TEST(BadInputSlides, WrongExtensionOpensByContent) {
  const std::string tiffAsPng = corpusPath("slides/tiff-named.png"), pngAsTif = corpusPath("slides/png-named.tif");
  recordCase("core openSlide slides/tiff-named.png", openAndRead(tiffAsPng));
  recordCase("core openSlide slides/png-named.tif", openAndRead(pngAsTif));
  EXPECT_EQ(openSlide(tiffAsPng)->levelSize(0), cv::Size(1024, 1024));
  EXPECT_EQ(openSlide(pngAsTif)->levelSize(0), cv::Size(512, 512));
  EXPECT_EQ(openSlide(pngAsTif)->vendor(), "image");
}

TEST(BadInputSlides, UnreadablePermissions) {
  if (permissionsIgnored(scratchDir("perm"))) {
    recordCase("core openSlide slides/unreadable.tif (chmod 000)", "skipped: running as root, permissions ignored");
    GTEST_SKIP() << "running as root: chmod 000 does not stop reading, case skipped";
  }
  const std::string path = corpusPath("slides/unreadable.tif");
  const std::string got = openAndRead(path);
  recordCase("core openSlide slides/unreadable.tif (chmod 000)", got);
  EXPECT_NE(got.find(path + ": cannot read file: Permission denied"), std::string::npos) << got;
}

// A folder named like a slide inside a stack folder is not taken as a slice.
TEST(BadInputSlides, FolderNamedLikeASlideIsNotASlice) {
  const Stack s = Stack::openFolder(corpusPath("stacks/withdir"));
  std::string names;
  for (size_t i = 0; i < s.size(); ++i) names += s.slice(i).name() + " ";
  recordCase("core Stack::openFolder stacks/withdir (dir section-02.tif)", "slices: " + names);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.slice(0).name(), "section-01.tif");
  EXPECT_EQ(s.slice(1).name(), "section-03.tif");
}

TEST(BadInputSlides, SpacesAndNonUtf8Paths) {
  for (const char* dir : {"paths/with space/stack dir", "paths/caf\xe9-\xff\xfe/stack"}) {
    const std::string file = corpusPath(std::string(dir) + "/section-01.tif");
    const std::string got = openAndRead(file);
    recordCase(std::string("core openSlide ") + dir + "/section-01.tif", got);
    EXPECT_EQ(got, "ok");
    const std::string missing = corpusPath(std::string(dir) + "/missing 1.tif");
    const std::string err = openAndRead(missing);
    recordCase(std::string("core openSlide ") + dir + "/missing 1.tif", err);
    EXPECT_NE(err.find(missing + ": file not found"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace wsi::robust
