// Damaged results through the core readers (issue 16): transforms.json with a matrix no
// registration produces — read directly, through a registration folder's export input and
// embedded in a project — and mask folders with absurd numbers. Each is refused with an IoError
// naming the file and the field.
#include <gtest/gtest.h>

#include "core/export/Export.h"
#include "core/lumen/MaskFolder.h"
#include "core/project/Project.h"
#include "core/register/RegistrationIo.h"
#include "tests/robust/RobustUtil.h"

namespace wsi::robust {
namespace {

struct ResultCase {
  const char* name;      // the corpus case
  const char* expected;  // after "<file>: "; empty: reads fine
};

void expectRefusal(const std::string& what, const std::string& file, const ResultCase& c, const std::string& got) {
  recordCase(what, got);
  if (std::string(c.expected).empty()) {
    EXPECT_EQ(got, "ok");
    return;
  }
  EXPECT_EQ(got.rfind("IoError: ", 0), 0u) << got;
  EXPECT_NE(got.find(file + ": " + c.expected), std::string::npos)
      << "expected '" << file << ": " << c.expected << "' in: " << got;
}

const ResultCase kTransforms[] = {
    {"valid", ""},
    {"singular", "transforms.slices[1].rois[0].matrix: singular matrix (determinant 0)"},
    {"1e300", "transforms.slices[1].whole_tissue: scale 1e+300 outside [0.001, 1000]"},
    {"shrunk", "transforms.slices[1].rois[0].regional: scale 0.0001 outside [0.001, 1000]"},
    {"shift", "transforms.slices[1].whole_tissue: translation 3e+09 px beyond 100 x the slide (2.62144e+07 px)"},
    {"perspective", "transforms.slices[1].rois[0].matrix: not an affine matrix: the last row must be [0, 0, 1]"},
};

class ImplausibleTransforms : public ::testing::TestWithParam<ResultCase> {};

TEST_P(ImplausibleTransforms, RefusedByTheReader) {
  const std::string file = corpusPath(std::string("json/transforms-") + GetParam().name + ".json");
  expectRefusal(std::string("core readTransformsJson json/transforms-") + GetParam().name + ".json", file, GetParam(),
                outcomeOf([&] { readTransformsJson(file); }));
}

// The export reads the registration folder's transforms.json (wsistack-cli export, the GUI's
// export of an opened result folder).
TEST_P(ImplausibleTransforms, RefusedByTheExportInput) {
  const std::string dir = corpusPath(std::string("json/reg-") + GetParam().name);
  expectRefusal(std::string("core exportInputFromFolder json/reg-") + GetParam().name, dir + "/transforms.json",
                GetParam(), outcomeOf([&] { exportInputFromFolder(dir); }));
}

std::string caseName(const ::testing::TestParamInfo<ResultCase>& pi) {
  std::string n = pi.param.name;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(BadInput, ImplausibleTransforms, ::testing::ValuesIn(kTransforms), caseName);

// A project embeds transforms.json: the same check, the field named below "result.".
TEST(BadInputResults, ProjectWithASingularMatrixIsRefused) {
  const std::string file = corpusPath("json/project-singular.wsiproj");
  const ResultCase c{"singular", "result.transforms.slices[1].rois[0].matrix: singular matrix (determinant 0)"};
  expectRefusal("core loadProject json/project-singular.wsiproj", file, c, outcomeOf([&] { loadProject(file); }));
}

const ResultCase kMaskFolders[] = {
    {"valid", ""},
    {"downsample-1e300", "downsample: must be in [0.001, 1000], got 1e+300"},
    {"downsample-zero", "downsample: must be in [0.001, 1000], got 0"},
    {"mpp-negative", "mpp[0]: must be in [0, 1000], got -0.5"},
    {"box-negative", "box: must lie in the reference slice with a positive size, got [400, 400, -200, 200]"},
};

class AbsurdMaskFolders : public ::testing::TestWithParam<ResultCase> {};

TEST_P(AbsurdMaskFolders, RefusedByTheReader) {
  const std::string dir = corpusPath(std::string("maskfolders/") + GetParam().name);
  RegisteredMasks m;
  const std::string got = outcomeOf([&] { m = readMaskFolder(dir); });
  const std::string what = std::string("core readMaskFolder maskfolders/") + GetParam().name;
  expectRefusal(what, dir + "/masks.json", GetParam(), got);
  if (got == "ok") {
    ASSERT_EQ(m.sections.size(), 2u);
    EXPECT_GT(cv::countNonZero(m.sections[1]), 600);  // the disc of radius 15 px came back
  }
}

INSTANTIATE_TEST_SUITE_P(BadInput, AbsurdMaskFolders, ::testing::ValuesIn(kMaskFolders), caseName);

}  // namespace
}  // namespace wsi::robust
