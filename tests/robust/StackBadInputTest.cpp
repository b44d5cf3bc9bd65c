// Odd stacks and ROIs through registerStack: a clear UsageError/IoError before any work, or a
// finished registration whose odd sections carry a flagged (fallback) or failed status.
#include <gtest/gtest.h>

#include <string>

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/project/Project.h"
#include "core/register/RegistrationIo.h"
#include "core/register/StackRegistrar.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

RegistrationParams wholeOnly() {
  RegistrationParams p;
  p.regionalEnabled = false;
  return p;
}

std::vector<std::string> files(const std::string& dir, std::initializer_list<const char*> names) {
  std::vector<std::string> out;
  for (const char* n : names) out.push_back(corpusPath(dir + "/" + n));
  return out;
}

std::string statuses(const StackRegistration& r) {
  std::string s = "ok: " + std::to_string(r.pairs.size()) + " pair(s);";
  for (const auto& p : r.pairs) {
    s += " " + std::to_string(p.fixed) + "->" + std::to_string(p.moving) + " " + toString(p.status);
    if (!p.message.empty()) s += " (" + p.message + ")";
  }
  return s;
}

// Registers, records the outcome (statuses or the error) and returns the result if any.
std::optional<StackRegistration> run(const std::string& name, const std::vector<std::string>& f,
                                     const std::vector<RoiSpec>& rois, const RegistrationParams& p,
                                     std::string* error = nullptr) {
  std::optional<StackRegistration> reg;
  std::string got = outcomeOf([&] { reg = registerStack(f, rois, p, Progress::none()); });
  if (reg) got = statuses(*reg);
  recordCase("core registerStack " + name, got);
  if (error) *error = got;
  return reg;
}

const RoiSpec kRoi{"v1", cv::Rect(400, 400, 200, 200)};

TEST(BadInputStack, OneSection) {
  const auto reg = run("stacks/one (1 section)", files("stacks/one", {"section-01.tif"}), {kRoi}, {});
  ASSERT_TRUE(reg);
  EXPECT_TRUE(reg->pairs.empty());
  EXPECT_TRUE(reg->finalToRef.at(0).at(0).isIdentity());
  EXPECT_EQ(reg->sliceStatus.at(0), StageStatus::Ok);
}

TEST(BadInputStack, VeryDifferentSizes) {
  const auto reg = run("stacks/sizes (1024², 384², 3072²)",
                       files("stacks/sizes", {"section-01.tif", "section-02.tif", "section-03.tif"}), {kRoi}, {});
  ASSERT_TRUE(reg);
  EXPECT_EQ(reg->sizes0.at(1), cv::Size(384, 384));
  EXPECT_EQ(reg->sizes0.at(2), cv::Size(3072, 3072));
  ASSERT_EQ(reg->pairs.size(), 2u);
  for (const auto& p : reg->pairs) EXPECT_NE(p.status, StageStatus::Failed) << p.message;
}

// An all-white section between two tissue sections: the pair must be flagged, never "ok".
TEST(BadInputStack, SectionWithoutTissueIsFlagged) {
  const auto reg =
      run("stacks/notissue (white middle)",
          files("stacks/notissue", {"section-01.tif", "section-02.tif", "section-03.tif"}), {kRoi}, wholeOnly());
  ASSERT_TRUE(reg);
  ASSERT_EQ(reg->pairs.size(), 2u);
  EXPECT_NE(reg->pairs[0].status, StageStatus::Ok) << "white section registered as ok";
}

// The reference itself has no tissue: an error naming it, or every pair flagged.
TEST(BadInputStack, ReferenceWithoutTissue) {
  std::string got;
  const auto reg = run("stacks/whiteref (white reference)",
                       files("stacks/whiteref", {"section-01.tif", "section-02.tif"}), {kRoi}, {}, &got);
  if (!reg) {
    EXPECT_NE(got.find("section-01.tif"), std::string::npos) << got;
    return;
  }
  ASSERT_EQ(reg->pairs.size(), 1u);
  EXPECT_NE(reg->pairs[0].status, StageStatus::Ok) << "pair onto a white reference registered as ok";
}

TEST(BadInputStack, DamagedMiddleSectionFailsAndTheStackGoesOn) {
  const auto f = files("stacks/badmiddle", {"section-01.tif", "section-02.tif", "section-03.tif"});
  const auto reg = run("stacks/badmiddle (truncated middle)", f, {kRoi}, wholeOnly());
  ASSERT_TRUE(reg);
  ASSERT_EQ(reg->pairs.size(), 2u);
  EXPECT_EQ(reg->pairs[0].status, StageStatus::Failed);
  EXPECT_NE(reg->pairs[0].message.find(f[1]), std::string::npos) << reg->pairs[0].message;
  EXPECT_EQ(reg->sliceStatus[1], StageStatus::Failed);
  EXPECT_EQ(reg->pairs[1].fixed, 0);  // section 3 registered onto section 1
  EXPECT_NE(reg->pairs[1].status, StageStatus::Failed);
}

TEST(BadInputStack, FolderGivenAsASliceFails) {
  const auto f = files("stacks/withdir", {"section-01.tif", "section-02.tif", "section-03.tif"});
  const auto reg = run("files stacks/withdir (a folder as slice 2)", f, {kRoi}, wholeOnly());
  ASSERT_TRUE(reg);
  ASSERT_EQ(reg->pairs.size(), 2u);
  EXPECT_EQ(reg->pairs[0].status, StageStatus::Failed);
  EXPECT_NE(reg->pairs[0].message.find("is a directory"), std::string::npos) << reg->pairs[0].message;
}

struct RoiCase {
  const char* name;
  cv::Rect box;
  const char* expected;  // nullptr = registers
};

TEST(BadInputStack, Rois) {
  const RoiCase cases[] = {
      {"outside", {2000, 2000, 100, 100}, "outside the reference slice"},
      {"partly outside", {1000, 1000, 100, 100}, "outside the reference slice"},
      {"negative x", {-5, 10, 100, 100}, "outside the reference slice"},
      {"zero width", {10, 10, 0, 10}, "the box has zero area"},
      {"negative height", {10, 10, 50, -4}, "the box has zero area"},
      {"on the bottom-right edge", {824, 824, 200, 200}, nullptr},
      {"one pixel at the corner", {1023, 1023, 1, 1}, nullptr},
  };
  const auto f = files("tiny", {"section-01.tif", "section-02.tif"});
  for (const auto& c : cases) {
    std::string got;
    const auto reg = run(std::string("tiny ROI ") + c.name, f, {{"r", c.box}}, {}, &got);
    if (!c.expected) {
      ASSERT_TRUE(reg) << c.name << ": " << got;
      EXPECT_EQ(reg->pairs.size(), 1u);
      for (const auto& m : reg->finalToRef[0]) EXPECT_TRUE(m.allFinite()) << c.name;
    } else {
      EXPECT_EQ(got.rfind("UsageError: usage: ROI r: ", 0), 0u) << c.name << ": " << got;
      EXPECT_NE(got.find(c.expected), std::string::npos) << c.name << ": " << got;
    }
  }
}

TEST(BadInputStack, SpacesAndNonUtf8Paths) {
  for (const char* dir : {"paths/with space/stack dir", "paths/caf\xe9-\xff\xfe/stack"}) {
    const auto reg = run(std::string(dir), files(dir, {"section-01.tif", "section-02.tif"}), {kRoi}, wholeOnly());
    ASSERT_TRUE(reg);
    EXPECT_EQ(reg->pairs.at(0).status, StageStatus::Ok) << reg->pairs[0].message;
  }
  const std::string dir = "paths/with space/stack dir";
  const auto reg =
      registerStack(files(dir, {"section-01.tif", "section-02.tif"}), {kRoi}, wholeOnly(), Progress::none());
  const std::string out = scratchDir("out with space");
  writeRegistration(out, reg, wholeOnly());
  EXPECT_EQ(readTransformsJson(out + "/transforms.json").files, reg.files);
}

// Slice paths that are not valid UTF-8 (legal on Linux): transforms.json and project files store
// them as {"bytes": hex} and read them back byte for byte; messages quoting them are written with
// U+FFFD. (nlohmann's dump threw type_error 316, naming no file, after the whole registration.)
TEST(BadInputStack, NonUtf8SlicePathsAreWrittenAndReadBack) {
  const std::string dir = "paths/caf\xe9-\xff\xfe/stack";
  const auto reg =
      registerStack(files(dir, {"section-01.tif", "section-02.tif"}), {kRoi}, wholeOnly(), Progress::none());
  const std::string out = scratchDir("out-non-utf8");
  const std::string got = outcomeOf([&] { writeRegistration(out, reg, wholeOnly()); });
  recordCase("core writeRegistration, non-UTF-8 slice paths", got);
  ASSERT_EQ(got, "ok");
  EXPECT_EQ(readTransformsJson(out + "/transforms.json").files, reg.files);
  const Json first = readJsonFile(out + "/transforms.json").at("slices").at(0).at("file");
  EXPECT_TRUE(first.is_object() && first.contains("bytes")) << first.dump();

  Project p;
  for (const std::string& f : reg.files) p.slices.push_back({f, false});
  p.rois.push_back({kRoi.name, kRoi.box0, "#ff0000"});
  const std::string project = out + "/stack.wsiproj";
  saveProject(project, p);
  const Project back = loadProject(project);
  ASSERT_EQ(back.slices.size(), 2u);
  EXPECT_EQ(back.slices[0].file, reg.files[0]);
  EXPECT_EQ(back.slices[1].file, reg.files[1]);
}

TEST(BadInputStack, EmptyStackAndBadReference) {
  std::string got;
  run("empty file list", {}, {kRoi}, {}, &got);
  EXPECT_NE(got.find("no slices to register"), std::string::npos) << got;
  RegistrationParams p;
  p.reference = 5;
  run("reference 5 of 1", files("stacks/one", {"section-01.tif"}), {kRoi}, p, &got);
  EXPECT_NE(got.find("slice 5 does not exist (stack has 1)"), std::string::npos) << got;
  run("unreadable reference", files("slides", {"truncated.tif", "empty.tif"}), {kRoi}, {}, &got);
  EXPECT_EQ(got.rfind("IoError: io: " + corpusPath("slides/truncated.tif"), 0), 0u) << got;
}

}  // namespace
}  // namespace wsi::robust
