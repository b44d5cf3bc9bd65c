#include "core/lumen/MaskFolder.h"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/common/Validate.h"
#include "core/register/TransformPlausibility.h"

namespace wsi {
namespace fs = std::filesystem;

namespace {

std::string sectionFile(size_t k) {
  char name[48];
  std::snprintf(name, sizeof name, "section-%02zu.png", k + 1);
  return name;
}

void writePng(const std::string& path, const cv::Mat& m) {
  const std::string part = path + ".part.png";
  bool ok = false;
  try {
    ok = cv::imwrite(part, m);
  } catch (const cv::Exception&) {
    ok = false;
  }
  std::error_code ec;
  if (ok) fs::rename(part, path, ec);
  if (!ok || ec) {
    fs::remove(part, ec);
    throw IoError(path, "cannot write mask image");
  }
}

// The numbers of masks.json that the mesh and the exports scale by: refused (field named) when no
// lumen run writes them, with the scale bounds of transforms.json (core/register/TransformPlausibility.h).
void checkMaskFolderFields(const RegisteredMasks& m, const std::string& index) {
  std::vector<std::string> problems;
  if (m.box0.width <= 0 || m.box0.height <= 0 || m.box0.x < 0 || m.box0.y < 0)
    problems.push_back("box: must lie in the reference slice with a positive size, got [" + check::str(m.box0.x) +
                       ", " + check::str(m.box0.y) + ", " + check::str(m.box0.width) + ", " +
                       check::str(m.box0.height) + "]");
  check::range(problems, "downsample", m.downsample, kMinPlausibleScale, kMaxPlausibleScale);
  check::range(problems, "mpp[0]", m.mppX, 0.0, kMaxPlausibleScale);  // 0: unknown
  check::range(problems, "mpp[1]", m.mppY, 0.0, kMaxPlausibleScale);
  if (problems.empty()) return;
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "; ") + p;
  throw IoError(index, text);
}

}  // namespace

void writeMaskFolder(const std::string& dir, const RegisteredMasks& masks, const std::vector<std::string>& slides,
                     const std::vector<LumenSectionReport>& reports) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "cannot create the mask folder");
  Json sections = Json::array();
  for (size_t k = 0; k < masks.sections.size(); ++k) {
    Json s = {{"index", k}, {"file", nullptr}};
    if (k < slides.size()) s["slide"] = pathToJson(slides[k]);
    if (k < reports.size()) s["lumen"] = reports[k].toJson();
    if (!masks.sections[k].empty()) {
      writePng((fs::path(dir) / sectionFile(k)).string(), masks.sections[k]);
      s["file"] = sectionFile(k);
    }
    sections.push_back(s);
  }
  writeJsonFile((fs::path(dir) / "masks.json").string(), {{"format", "wsistack-masks"},
                                                          {"format_version", 1},
                                                          {"roi", masks.roiName},
                                                          {"box", rectToJson(masks.box0)},
                                                          {"downsample", masks.downsample},
                                                          {"mpp", {masks.mppX, masks.mppY}},
                                                          {"sections", sections}});
}

RegisteredMasks readMaskFolder(const std::string& dir) {
  const std::string index = (fs::path(dir) / "masks.json").string();
  const Json j = readJsonFile(index);
  RegisteredMasks m;
  std::vector<std::string> files;
  try {
    m.roiName = j.at("roi").get<std::string>();
    m.box0 = rectFromJson(j.at("box"), index);
    m.downsample = j.at("downsample").get<double>();
    m.mppX = j.at("mpp").at(0).get<double>();
    m.mppY = j.at("mpp").at(1).get<double>();
    for (const auto& s : j.at("sections"))
      files.push_back(s.at("file").is_null() ? "" : s.at("file").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw IoError(index, std::string("malformed: ") + e.what());
  } catch (const UsageError& e) {
    throw IoError(index, e.reason());
  }
  checkMaskFolderFields(m, index);
  for (const auto& f : files) {
    if (f.empty()) {
      m.sections.emplace_back();
      continue;
    }
    const std::string path = (fs::path(dir) / f).string();
    cv::Mat s = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (s.empty()) throw IoError(path, "cannot read mask image");
    if (s.size() != m.maskSize()) throw IoError(path, "mask size does not match masks.json");
    m.sections.push_back(s >= 128);
  }
  return m;
}

std::vector<std::pair<int, std::string>> flaggedMaskSections(const std::string& dir) {
  const std::string index = (fs::path(dir) / "masks.json").string();
  const Json j = readJsonFile(index);
  std::vector<std::pair<int, std::string>> out;
  try {
    const Json& sections = j.at("sections");
    for (size_t k = 0; k < sections.size(); ++k) {
      const Json& lumen = sections[k].value("lumen", Json::object());
      if (lumen.value("status", std::string()) != "flagged") continue;
      const Json flags = lumen.value("flags", Json::array());
      out.emplace_back(sections[k].value("index", int(k)) + 1,
                       flags.empty() ? std::string() : flags[0].get<std::string>());
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(index, std::string("malformed lumen report: ") + e.what());
  }
  return out;
}

}  // namespace wsi
