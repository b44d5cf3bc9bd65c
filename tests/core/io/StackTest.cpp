#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/Error.h"
#include "core/io/NaturalSort.h"
#include "core/io/PyramidTiffWriter.h"
#include "core/io/Stack.h"
#include "tests/core/io/IoTestUtil.h"

namespace wsi {
namespace {

namespace fs = std::filesystem;

TEST(NaturalSort, DigitsNumericallyCaseInsensitive) {
  EXPECT_TRUE(naturalLess("s2", "s10"));
  EXPECT_FALSE(naturalLess("s10", "s2"));
  EXPECT_TRUE(naturalLess("S2.svs", "s10.svs"));
  EXPECT_TRUE(naturalLess("slide_a", "Slide_B"));
  EXPECT_TRUE(naturalLess("s09", "s10"));
  EXPECT_TRUE(naturalLess("s1", "s1a"));
  EXPECT_FALSE(naturalLess("x", "x"));
  std::vector<std::string> v = {"sec10.tif", "sec1.tif", "Sec2.tif", "sec100.tif", "sec20.tif"};
  std::sort(v.begin(), v.end(), naturalLess);
  EXPECT_EQ(v, (std::vector<std::string>{"sec1.tif", "Sec2.tif", "sec10.tif", "sec20.tif", "sec100.tif"}));
}

TEST(Stack, OpenFolderSortsSkipsAndReportsBadSlice) {
  const std::string dir = test::scratchDir("stack_folder");
  for (const char* n : {"s10.tif", "s2.tif", "s1.tif"})
    writePyramidTiff(dir + "/" + n, test::patternImage(300, 200), {});
  std::ofstream(dir + "/s3.svs") << "not a slide";
  std::ofstream(dir + "/.hidden.tif") << "x";
  std::ofstream(dir + "/s4.tif.part") << "x";
  std::ofstream(dir + "/readme.txt") << "x";
  const Stack st = Stack::openFolder(dir);
  ASSERT_EQ(st.size(), 4u);
  EXPECT_EQ(st.slice(0).name(), "s1.tif");
  EXPECT_EQ(st.slice(1).name(), "s2.tif");
  EXPECT_EQ(st.slice(2).name(), "s3.svs");
  EXPECT_EQ(st.slice(3).name(), "s10.tif");
  const SliceMetadata m = st.slice(3).metadata();
  EXPECT_EQ(m.size, cv::Size(300, 200));
  EXPECT_EQ(m.vendor, "generic-tiff");
  EXPECT_EQ(st.slice(3).source(), st.slice(3).source());  // cached
  try {
    st.slice(2).source();
    FAIL() << "bad slice opened";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("s3.svs"), std::string::npos) << e.what();
  }
  EXPECT_NE(st.slice(2).tryOpen().find("s3.svs"), std::string::npos);
  EXPECT_EQ(st.slice(1).tryOpen(), "");
}

TEST(Stack, EmptyFolderAndMissingFolder) {
  const std::string dir = test::scratchDir("stack_empty");
  std::ofstream(dir + "/notes.txt") << "x";
  try {
    Stack::openFolder(dir);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no slides found in " + dir), std::string::npos) << e.what();
  }
  EXPECT_THROW(Stack::openFolder(dir + "/nope"), IoError);
}

TEST(Stack, ReorderAndExclude) {
  Stack st = Stack::openFiles({"/x/b10.svs", "/x/b2.svs", "/x/a.svs", "/x/b1.svs"});
  auto names = [&] {
    std::string s;
    for (size_t i = 0; i < st.size(); ++i) s += st.slice(i).name() + " ";
    return s;
  };
  EXPECT_EQ(names(), "a.svs b1.svs b2.svs b10.svs ");
  st.move(3, 0);
  EXPECT_EQ(names(), "b10.svs a.svs b1.svs b2.svs ");
  st.move(0, 2);
  EXPECT_EQ(names(), "a.svs b1.svs b10.svs b2.svs ");
  st.setExcluded(1, true);
  st.setExcluded(3, true);
  EXPECT_EQ(st.activeIndices(), (std::vector<size_t>{0, 2}));
  st.move(1, 3);  // the excluded flag travels with its slice
  EXPECT_EQ(names(), "a.svs b10.svs b2.svs b1.svs ");
  EXPECT_EQ(st.activeIndices(), (std::vector<size_t>{0, 1}));
  EXPECT_THROW(st.slice(0).source(), IoError);  // missing file reported on access
  EXPECT_THROW(st.move(0, 9), UsageError);
  const Stack unsorted = Stack::openFiles({"/x/b10.svs", "/x/b2.svs"}, false);
  EXPECT_EQ(unsorted.slice(0).name(), "b10.svs");
}

}  // namespace
}  // namespace wsi
