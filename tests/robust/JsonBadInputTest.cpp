// Damaged parameter, transforms and project files through the core readers: an error that names
// the file and the problem (and the field where there is one).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/Json.h"
#include "core/project/Project.h"
#include "core/register/RegistrationIo.h"
#include "tests/robust/BadCorpus.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

struct JsonCase {
  const char* file;      // under json/
  const char* type;      // expected exception type: "IoError", "UsageError" or "ok"
  const char* expected;  // fragment of the message after "<file>: "
};

std::string caseName(const char* file) {
  std::string n = file;
  std::replace_if(
      n.begin(), n.end(), [](char ch) { return !std::isalnum(uint8_t(ch)); }, '_');
  return n;
}

void checkOutcome(const std::string& what, const JsonCase& c, const std::string& path, const std::string& got) {
  recordCase(what + " json/" + c.file, got);
  if (std::string(c.type) == "ok") {
    EXPECT_EQ(got, "ok");
    return;
  }
  EXPECT_EQ(got.rfind(std::string(c.type) + ": ", 0), 0u) << got;
  EXPECT_NE(got.find(path + ": "), std::string::npos) << "file not named: " << got;
  EXPECT_NE(got.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << got;
}

// --- params (RegistrationParams via readJsonFile + paramsFromJson, as the CLI's --params) ---
const JsonCase kParams[] = {
    {"params-valid.json", "ok", ""},
    {"params-inf.json", "IoError", "not valid JSON"},
    {"params-nan.json", "IoError", "not valid JSON"},
    {"params-string.json", "UsageError", "regional.distancePenalty: must be a number"},
    {"params-levels0.json", "UsageError", "regional.levels: must be in [1, 8], got 0"},
    {"params-truncated.json", "IoError", "not valid JSON"},
    {"params-empty.json", "IoError", "not valid JSON"},
    {"params-array.json", "UsageError", "parameters must be a JSON object"},
};

class ParamsFiles : public ::testing::TestWithParam<JsonCase> {};
TEST_P(ParamsFiles, ClearOutcome) {
  const std::string path = corpusPath(std::string("json/") + GetParam().file);
  checkOutcome("core paramsFromJson", GetParam(), path,
               outcomeOf([&] { paramsFromJson<RegistrationParams>(readJsonFile(path), path); }));
}
INSTANTIATE_TEST_SUITE_P(BadInput, ParamsFiles, ::testing::ValuesIn(kParams),
                         [](const auto& pi) { return caseName(pi.param.file); });

// A misspelt top-level key ("regionl") is silently ignored by paramsFromJson: the run uses the
// defaults the user thought they had changed. The project reader rejects unknown keys
// (checkJsonShape); the CLI's --params does not. Reported to the lead (core/common/Json.inl).
TEST(BadInputJson, ParamsWithAMisspeltKeyAreRejected) {
  const std::string path = corpusPath("json/params-typo.json");
  const std::string got = outcomeOf([&] { paramsFromJson<RegistrationParams>(readJsonFile(path), path); });
  recordCase("core paramsFromJson json/params-typo.json", got);
  EXPECT_NE(got.find("regionl: unknown key"), std::string::npos) << got;
}

// Found by fuzz_params (UBSan): an integer parameter given as a number too large for int, e.g.
// {"wholeTissue": {"analysisMaxSide": 1e64}}, reaches nlohmann's get<int>() as a double: undefined
// behaviour (from_json.hpp:356, "1.03e+64 is outside the range of representable values of type
// 'int'"); in a release build it becomes INT_MIN and only then fails the range check with a
// confusing "got -2147483648". Reported to the lead (paramsFromJson could run checkJsonShape first,
// as the project reader does).
TEST(BadInputJson, HugeIntegerParameterIsRejectedByName) {
  const std::string path = scratchDir("params-huge") + "/params.json";
  writeBytes(path, R"({"wholeTissue": {"analysisMaxSide": 1e64}})");
  const std::string got = outcomeOf([&] { paramsFromJson<RegistrationParams>(readJsonFile(path), path); });
  recordCase("core paramsFromJson analysisMaxSide 1e64", got);
  EXPECT_NE(got.find("wholeTissue.analysisMaxSide: must be a whole number"), std::string::npos) << got;
}

// --- transforms.json (readTransformsJson, as the evaluator and the project) ---
const JsonCase kTransforms[] = {
    {"transforms-valid.json", "ok", ""},
    {"reg-valid/transforms.json", "ok", ""},
    {"transforms-inf.json", "IoError", "not valid JSON"},
    {"transforms-nan.json", "IoError", "not valid JSON"},
    {"transforms-null.json", "IoError", "3x3 array of numbers"},
    {"transforms-truncated.json", "IoError", "not valid JSON"},
    {"transforms-roicount.json", "IoError", "different number of ROIs"},
    {"transforms-reference.json", "IoError", "transforms.reference: out of range"},
    {"params-valid.json", "IoError", "transforms"},
    {"no-such-transforms.json", "IoError", "cannot open file"},
};

class TransformsFiles : public ::testing::TestWithParam<JsonCase> {};
TEST_P(TransformsFiles, ClearOutcome) {
  const std::string path = corpusPath(std::string("json/") + GetParam().file);
  checkOutcome("core readTransformsJson", GetParam(), path, outcomeOf([&] { readTransformsJson(path); }));
}
INSTANTIATE_TEST_SUITE_P(BadInput, TransformsFiles, ::testing::ValuesIn(kTransforms),
                         [](const auto& pi) { return caseName(pi.param.file); });

// --- project files (loadProject) ---
const JsonCase kProjects[] = {
    {"project-valid.wsiproj", "ok", ""},
    {"project-truncated.wsiproj", "IoError", "not valid JSON"},
    {"project-empty.wsiproj", "IoError", "not valid JSON"},
    {"project-binary.wsiproj", "IoError", "not valid JSON"},
    {"project-version.wsiproj", "IoError", "format_version: unknown version 99"},
    {"project-inf.wsiproj", "IoError", "not valid JSON"},
    {"project-colour.wsiproj", "IoError", "rois[0].colour: must be \"#rrggbb\", got \"green\""},
    {"project-box.wsiproj", "IoError", "rois[0].box: a box must be [x, y, width, height] in whole pixels"},
    {"project-utf8.wsiproj", "IoError", "not valid JSON"},
    {"project-deep.wsiproj", "IoError", "rois[0]"},
    {"project-refexcluded.wsiproj", "IoError", "reference: slice 0 is excluded"},
    {"project-missingslide.wsiproj", "ok", ""},  // a missing slide fails when the stack opens it
    {"no-such-project.wsiproj", "IoError", "cannot open file"},
};

class ProjectFiles : public ::testing::TestWithParam<JsonCase> {};
TEST_P(ProjectFiles, ClearOutcome) {
  const std::string path = corpusPath(std::string("json/") + GetParam().file);
  checkOutcome("core loadProject", GetParam(), path, outcomeOf([&] { loadProject(path); }));
}
INSTANTIATE_TEST_SUITE_P(BadInput, ProjectFiles, ::testing::ValuesIn(kProjects),
                         [](const auto& pi) { return caseName(pi.param.file); });

// The valid project comes back with its result, so the damaged copies test the reader and not
// a broken base file.
TEST(BadInputJson, ValidProjectRoundTrips) {
  const Project p = loadProject(corpusPath("json/project-valid.wsiproj"));
  ASSERT_EQ(p.slices.size(), 2u);
  ASSERT_TRUE(p.result.has_value());
  EXPECT_EQ(p.result->registration->files.size(), 2u);
  EXPECT_EQ(p.rois.at(0).colour, "#00ff00");
}

}  // namespace
}  // namespace wsi::robust
