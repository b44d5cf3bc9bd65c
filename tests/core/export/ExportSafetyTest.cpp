#include <gtest/gtest.h>

#include <fstream>

#include "core/common/Error.h"
#include "core/export/OutputFolder.h"
#include "tests/core/export/ExportFixture.h"

using namespace wsi;
using wsi::testing::ExportFixture;
namespace fs = std::filesystem;

namespace {

// Cancels after `after` progress reports.
class CancelAfter : public ProgressSink {
 public:
  CancelAfter(CancelToken& t, int after) : m_token(t), m_after(after) {}
  void report(ProgressStage, int, int, const std::string&) override {
    if (--m_after <= 0) m_token.cancel();
  }

 private:
  CancelToken& m_token;
  int m_after;
};

class ExportSafetyTest : public ExportFixture {};

size_t fileCount(const std::string& dir) {
  std::error_code ec;
  return fs::exists(dir) ? size_t(std::distance(fs::directory_iterator(dir, ec), fs::directory_iterator())) : 0;
}

}  // namespace

TEST_F(ExportSafetyTest, CancelledStackExportLeavesNoFileAndNoFolder) {
  const std::string out = outDir("cancel");
  CancelToken token;
  CancelAfter sink(token, 2);  // during the second section
  Progress progress(&sink, &token);
  EXPECT_THROW(runExport(input(), ExportParams{}, out, progress), Cancelled);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExportSafetyTest, CancelledMultiFileExportRemovesTheFilesItFinished) {
  const std::string out = outDir("cancel-multi");
  fs::create_directories(out);
  std::ofstream(out + "/keep.txt") << "not ours";
  CancelToken token;
  CancelAfter sink(token, 3);  // after two TransformParameters files were complete
  Progress progress(&sink, &token);
  ExportParams p;
  p.kind = ExportKind::Elastix;
  p.force = true;
  EXPECT_THROW(runExport(input(), p, out, progress), Cancelled);
  EXPECT_EQ(fileCount(out), 1u);
  EXPECT_TRUE(fs::exists(out + "/keep.txt"));
}

TEST_F(ExportSafetyTest, NonEmptyFolderNeedsForce) {
  const std::string out = outDir("nonempty");
  fs::create_directories(out);
  std::ofstream(out + "/other.txt") << "x";
  ExportParams p;
  p.kind = ExportKind::Transforms;
  try {
    runExport(input(), p, out, Progress::none());
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
    EXPECT_EQ(e.subject(), out);
  }
  EXPECT_EQ(fileCount(out), 1u);
  p.force = true;
  EXPECT_EQ(runExport(input(), p, out, Progress::none()).files.size(), 1u);
  EXPECT_EQ(fileCount(out), 2u);
}

TEST_F(ExportSafetyTest, FolderThatCannotBeCreatedIsAnIoErrorNamingIt) {
  const std::string base = outDir("blocked");
  fs::create_directories(base);
  std::ofstream(base + "/afile") << "x";
  const std::string out = base + "/afile/sub";  // below a regular file: fails even for root
  try {
    runExport(input(), ExportParams{}, out, Progress::none());
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), out);
    EXPECT_NE(std::string(e.what()).find("export folder"), std::string::npos) << e.what();
  }
}

TEST_F(ExportSafetyTest, ReadOnlyFolderIsAnIoErrorNamingIt) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permission bits do not stop root";
  const std::string out = outDir("readonly");
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    runExport(input(), ExportParams{}, out, Progress::none());
    ADD_FAILURE() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.subject(), out);
    EXPECT_NE(std::string(e.what()).find("cannot write into the export folder"), std::string::npos) << e.what();
  }
  fs::permissions(out, fs::perms::owner_all);
}

TEST_F(ExportSafetyTest, InputsAreNeverWritten) {
  // Exporting transforms into the registration's own folder would replace its transforms.json.
  const std::string out = outDir("inputs");
  fs::create_directories(out);
  std::ofstream(out + "/transforms.json") << "{}";
  ExportInput in = input();
  in.inputs.push_back(out + "/transforms.json");
  ExportParams p;
  p.kind = ExportKind::Transforms;
  p.force = true;
  EXPECT_THROW(runExport(in, p, out, Progress::none()), UsageError);
  std::ifstream s(out + "/transforms.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(s), {}), "{}");
}

TEST_F(ExportSafetyTest, BadParametersAndUnknownRoiAreUsageErrors) {
  ExportParams p;
  p.downsample = 0.5;
  EXPECT_THROW(runExport(input(), p, outDir("bad"), Progress::none()), UsageError);
  // An unknown name is refused where the parameters are read, with every problem and the names.
  try {
    paramsFromJson<ExportParams>(Json{{"format", "png"}, {"kind", "movie"}, {"downsample", 0.5}}, "export.json");
    FAIL();
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("format: must be one of tiff, ome-tiff, got \"png\""), std::string::npos) << what;
    EXPECT_NE(what.find("kind: must be one of roi-stack, whole-stack,"), std::string::npos) << what;
    EXPECT_NE(what.find("downsample: must be in [1, 4096]"), std::string::npos) << what;
  }
  p = ExportParams{};
  p.roi = "nope";
  try {
    runExport(input(), p, outDir("bad"), Progress::none());
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no ROI named 'nope'"), std::string::npos) << e.what();
  }
  p = ExportParams{};
  p.kind = ExportKind::Masks;
  EXPECT_THROW(runExport(input(), p, outDir("bad"), Progress::none()), UsageError);  // no masks
  EXPECT_FALSE(fs::exists(outDir("bad")));
}
