#include "tests/robust/BadResults.h"

#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/common/Json.h"
#include "core/lumen/MaskFolder.h"
#include "tests/robust/BadCorpus.h"

namespace wsi::robust {
namespace fs = std::filesystem;

namespace {

// Each case replaces one matrix of slice 1 (the moving section) of json/reg-valid/transforms.json.
struct MatrixCase {
  const char* name;
  const char* field;  // "whole_tissue" or "rois/0/matrix" (a JSON pointer below the slice)
  Json matrix;
};

std::vector<MatrixCase> matrixCases() {
  return {
      {"singular", "rois/0/matrix", Json::parse("[[1, 2, 10], [2, 4, 20], [0, 0, 1]]")},
      {"1e300", "whole_tissue", Json::parse("[[1e300, 0, 0], [0, 1, 0], [0, 0, 1]]")},
      {"shrunk", "rois/0/regional", Json::parse("[[1e-4, 0, 0], [0, 1e-4, 0], [0, 0, 1]]")},
      {"shift", "whole_tissue", Json::parse("[[1, 0, 3e9], [0, 1, 0], [0, 0, 1]]")},
      {"perspective", "rois/0/matrix", Json::parse("[[1, 0, 0], [0, 1, 0], [0.5, 0, 1]]")},
  };
}

}  // namespace

void makeImplausibleTransforms(const fs::path& jsonDir) {
  const Json valid = readJsonFile((jsonDir / "reg-valid/transforms.json").string());
  for (const MatrixCase& c : matrixCases()) {
    Json t = valid;
    t.at("slices").at(1).at(Json::json_pointer(std::string("/") + c.field)) = c.matrix;
    const std::string text = dumpJson(t);
    writeBytes((jsonDir / ("transforms-" + std::string(c.name) + ".json")).string(), text);
    const fs::path reg = jsonDir / ("reg-" + std::string(c.name));
    fs::copy(jsonDir / "reg-valid", reg, fs::copy_options::recursive);
    writeBytes((reg / "transforms.json").string(), text);
  }
  Json project = readJsonFile((jsonDir / "project-valid.wsiproj").string());
  project.at("result").at("transforms").at("slices").at(1).at("rois").at(0).at("matrix") = matrixCases()[0].matrix;
  writeBytes((jsonDir / "project-singular.wsiproj").string(), dumpJson(project));
}

void makeMaskFolders(const fs::path& dir) {
  RegisteredMasks m;
  m.roiName = "v1";
  m.box0 = cv::Rect(400, 400, 200, 200);
  m.downsample = 2;
  m.mppX = m.mppY = 0.5;
  for (int k = 0; k < 2; ++k) {
    cv::Mat s(m.maskSize(), CV_8UC1, cv::Scalar(0));
    cv::circle(s, {50 + 2 * k, 50}, 15, cv::Scalar(255), cv::FILLED);
    m.sections.push_back(s);
  }
  writeMaskFolder((dir / "valid").string(), m);
  const Json valid = readJsonFile((dir / "valid/masks.json").string());
  const std::vector<std::pair<std::string, std::pair<std::string, Json>>> cases = {
      {"downsample-1e300", {"/downsample", 1e300}},
      {"downsample-zero", {"/downsample", 0}},
      {"mpp-negative", {"/mpp/0", -0.5}},
      {"box-negative", {"/box/2", -200}},
  };
  for (const auto& [name, change] : cases) {
    fs::copy(dir / "valid", dir / name, fs::copy_options::recursive);
    Json j = valid;
    j.at(Json::json_pointer(change.first)) = change.second;
    writeBytes((dir / name / "masks.json").string(), dumpJson(j));
  }
}

}  // namespace wsi::robust
