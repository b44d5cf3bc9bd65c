// Bad lumen masks through the mask importer (core/lumen/MaskImport.h) onto the two-section
// registration json/reg-valid: an IoError naming the mask file and the problem, or an import whose
// report flags the section ("empty mask", "no file …").
#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/lumen/MaskImport.h"
#include "core/lumen/RoiFrame.h"
#include "core/register/RegistrationIo.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

struct MaskCase {
  const char* folder;    // under masks/
  const char* expected;  // IoError fragment (after "<section-02 mask file>: "), or a report note with "note:"
};

const MaskCase kCases[] = {
    {"good", "note:matched"},
    {"allzero", "note:empty mask"},
    {"missing", "note:no file section-02_mask.png"},
    {"aspect", "mask is 300x200, its aspect ratio does not match the slide (1024x1024)"},
    {"larger", "mask is 2048x2048, larger than the slide (1024x1024)"},
    {"emptyfile", "cannot read mask image"},
    {"truncated", "cannot read mask image"},
    {"hugeclaim", "cannot read mask image"},
    {"folder", "note:no file section-02_mask.png"},  // a folder named like the mask is not taken
    {"tiny1px", "note:matched"},
    {"rgb16", "note:matched"},
};

class MaskImport : public ::testing::TestWithParam<MaskCase> {};

TEST_P(MaskImport, ClearOutcome) {
  const MaskCase c = GetParam();
  const StackTransforms t = readTransformsJson(corpusPath("json/reg-valid/transforms.json"));
  const RoiFrame frame = roiFrame(t, 0, 0);
  const std::string dir = corpusPath(std::string("masks/") + c.folder);
  const std::string file = dir + "/section-02_mask.png";
  MaskImportParams params;
  MaskImportReport report;
  std::optional<RegisteredMasks> masks;
  std::string got = outcomeOf([&] {
    report = matchMaskFiles(t.files, dir, params);
    masks = importMasks(frame, report, params);
  });
  if (masks) got = "ok: section 2 note '" + report.sections.at(1).note + "'";
  recordCase(std::string("core importMasks masks/") + c.folder, got);
  const std::string expected = c.expected;
  if (expected.rfind("note:", 0) == 0) {
    ASSERT_TRUE(masks) << got;
    EXPECT_EQ(report.sections.at(1).note, expected.substr(5));
    EXPECT_EQ(report.sections.at(0).note, "matched");
    ASSERT_EQ(masks->sections.size(), 2u);
    EXPECT_GT(cv::countNonZero(masks->sections[0]), 0) << "section 1's good mask is empty after import";
    if (!masks->sections[1].empty()) {
      EXPECT_EQ(masks->sections[1].size(), masks->sections[0].size());
    }
  } else {
    EXPECT_EQ(got.rfind("IoError: io: " + file + ": ", 0), 0u) << got;
    EXPECT_NE(got.find(expected), std::string::npos) << "expected '" << expected << "' in: " << got;
  }
}

INSTANTIATE_TEST_SUITE_P(BadInput, MaskImport, ::testing::ValuesIn(kCases),
                         [](const auto& pi) { return std::string(pi.param.folder); });

TEST(BadInputMasks, MissingFolderAndBadPattern) {
  const StackTransforms t = readTransformsJson(corpusPath("json/reg-valid/transforms.json"));
  const std::string dir = corpusPath("masks/no-such-folder");
  std::string got = outcomeOf([&] { matchMaskFiles(t.files, dir, {}); });
  recordCase("core matchMaskFiles masks/no-such-folder", got);
  EXPECT_EQ(got, "IoError: io: " + dir + ": mask folder does not exist");
  got = outcomeOf([&] { paramsFromJson<MaskImportParams>(Json{{"frame", "sideways"}}, "import.json"); });
  recordCase("core importMasks frame \"sideways\"", got);
  EXPECT_NE(got.find("frame"), std::string::npos) << got;
}

}  // namespace
}  // namespace wsi::robust
