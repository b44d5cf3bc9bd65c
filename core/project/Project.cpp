#include "core/project/Project.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/common/Error.h"
#include "core/common/JsonShape.h"
#include "core/project/ResultJson.h"
#include "core/register/RegistrationIo.h"

namespace wsi {
namespace {

// Field access that names the field in its error.
class Reader {
 public:
  explicit Reader(std::string subject) : m_subject(std::move(subject)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw IoError(m_subject, field + ": " + reason);
  }
  const Json& at(const Json& obj, const char* key, const std::string& field) const {
    if (!obj.is_object()) fail(field, "must be an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(field.empty() ? key : field + "." + key, "missing");
    return *it;
  }
  int integer(const Json& v, const std::string& field) const {
    if (!v.is_number_integer() || v.get<std::int64_t>() < INT32_MIN || v.get<std::int64_t>() > INT32_MAX)
      fail(field, "must be a whole number, got " + v.dump());
    return v.get<int>();
  }
  std::string string(const Json& v, const std::string& field) const {
    if (!v.is_string()) fail(field, "must be a string, got " + v.dump());
    return v.get<std::string>();
  }
  bool boolean(const Json& v, const std::string& field) const {
    if (!v.is_boolean()) fail(field, "must be true or false, got " + v.dump());
    return v.get<bool>();
  }
  const Json& array(const Json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, "must be a list, got " + typeName(v));
    return v;
  }
  // A "field: reason" problem as produced by validate() / checkJsonShape.
  [[noreturn]] void failProblem(const std::string& problem) const {
    const size_t colon = problem.find(": ");
    if (colon == std::string::npos) fail("(project)", problem);
    fail(problem.substr(0, colon), problem.substr(colon + 2));
  }
  static std::string typeName(const Json& v) { return v.type_name(); }
  const std::string& subject() const { return m_subject; }

 private:
  std::string m_subject;
};

std::string resolve(const std::string& file, const std::string& baseDir) {
  if (baseDir.empty() || file.empty()) return file;
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

void readHeader(const Reader& rd, const Json& j) {
  if (!j.is_object()) rd.fail("(top level)", "must be a JSON object, got " + Reader::typeName(j));
  const std::string format = rd.string(rd.at(j, "format", ""), "format");
  if (format != "wsistack-project") rd.fail("format", "must be \"wsistack-project\", got \"" + format + "\"");
  const int version = rd.integer(rd.at(j, "format_version", ""), "format_version");
  if (version < 1 || version > Project::kFormatVersion)
    rd.fail("format_version", "unknown version " + std::to_string(version) + " (this program reads versions 1 to " +
                                  std::to_string(Project::kFormatVersion) + ")");
  static const char* known[] = {"format", "format_version", "slices", "reference", "rois", "params", "result"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return it.key() == k; }) ==
        std::end(known))
      rd.fail(it.key(), "unknown key");
}

std::vector<ProjectSlice> readSlices(const Reader& rd, const Json& j, const std::string& baseDir) {
  std::vector<ProjectSlice> out;
  const Json& arr = rd.array(rd.at(j, "slices", ""), "slices");
  for (size_t i = 0; i < arr.size(); ++i) {
    const std::string f = "slices[" + std::to_string(i) + "]";
    ProjectSlice s;
    const Json& file = rd.at(arr[i], "file", f);
    s.file = resolve(file.is_object() ? pathFromJson(file, rd.subject()) : rd.string(file, f + ".file"), baseDir);
    if (arr[i].contains("excluded")) s.excluded = rd.boolean(arr[i]["excluded"], f + ".excluded");
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<ProjectRoi> readRois(const Reader& rd, const Json& j) {
  std::vector<ProjectRoi> out;
  if (!j.contains("rois")) return out;
  const Json& arr = rd.array(j["rois"], "rois");
  for (size_t i = 0; i < arr.size(); ++i) {
    const std::string f = "rois[" + std::to_string(i) + "]";
    ProjectRoi r;
    r.name = rd.string(rd.at(arr[i], "name", f), f + ".name");
    try {
      r.box0 = rectFromJson(rd.at(arr[i], "box", f), f + ".box");
    } catch (const UsageError& e) {
      rd.fail(f + ".box", e.reason() + ", got " + arr[i]["box"].dump());
    }
    if (arr[i].contains("colour")) r.colour = rd.string(arr[i]["colour"], f + ".colour");
    out.push_back(std::move(r));
  }
  return out;
}

RegistrationParams readParams(const Reader& rd, const Json& j) {
  if (!j.contains("params")) return {};
  Json given = j["params"];
  if (given.is_object()) given.erase("reference");  // derived from the project's reference, not read
  RegistrationParams p;
  if (const auto problems = readParams(given, p); !problems.empty()) rd.failProblem("params." + problems.front());
  return p;
}

std::vector<std::vector<double>> readDice(const Reader& rd, const Json& r, size_t rois, size_t slices) {
  std::vector<std::vector<double>> out;
  if (!r.contains("dice") || r["dice"].is_null()) return out;
  const Json& d = rd.array(r["dice"], "result.dice");
  if (d.size() != rois) rd.fail("result.dice", "must hold one list per ROI (" + std::to_string(rois) + ")");
  for (size_t i = 0; i < d.size(); ++i) {
    const std::string f = "result.dice[" + std::to_string(i) + "]";
    rd.array(d[i], f);
    if (d[i].size() + 1 > std::max<size_t>(slices, 1)) rd.fail(f, "more values than consecutive pairs");
    std::vector<double> values;
    for (const Json& v : d[i]) {
      if (v.is_null()) values.push_back(std::nan(""));
      else if (!v.is_number() || !(v.get<double>() >= 0 && v.get<double>() <= 1))
        rd.fail(f, "values must be numbers in [0, 1] or null, got " + v.dump());
      else values.push_back(v.get<double>());
    }
    out.push_back(std::move(values));
  }
  return out;
}

Json diceToJson(const std::vector<std::vector<double>>& dice) {
  Json out = Json::array();
  for (const auto& roi : dice) {
    Json values = Json::array();
    for (double v : roi) values.push_back(std::isfinite(v) ? Json(v) : Json());
    out.push_back(values);
  }
  return out;
}

std::optional<ProjectResult> readResult(const Reader& rd, const Json& j, const RegistrationParams& fallbackParams) {
  if (!j.contains("result") || j["result"].is_null()) return std::nullopt;
  const Json& r = j["result"];
  ProjectResult out;
  out.transforms = rd.at(r, "transforms", "result");
  for (auto it = r.begin(); it != r.end(); ++it)
    if (it.key() != "transforms" && it.key() != "report" && it.key() != "dice" && it.key() != "lumen")
      rd.fail("result." + it.key(), "unknown key");
  out.report = r.contains("report") ? r["report"] : Json();
  if (!out.report.is_null() && !out.report.is_object()) rd.fail("result.report", "must be an object");
  try {
    out.registration =
        std::make_shared<const StackRegistration>(registrationFromJson(out.transforms, out.report, rd.subject()));
  } catch (const IoError& e) {
    throw IoError(rd.subject(), "result." + e.reason());
  }
  out.dicePerRoi = readDice(rd, r, out.registration->rois.size(), out.registration->files.size());
  if (r.contains("lumen")) {
    try {
      out.lumen = lumenFromJson(r["lumen"], out.registration->files.size(), rd.subject());
    } catch (const IoError& e) {
      throw IoError(rd.subject(), "result." + e.reason());
    }
  }
  out.params = fallbackParams;  // older files: the project's parameters
  out.params.reference = out.registration->reference;
  if (out.transforms.contains("params")) {
    if (const auto problems = readParams(out.transforms["params"], out.params); !problems.empty())
      rd.failProblem("result.transforms.params." + problems.front());
  }
  return out;
}

}  // namespace

std::vector<std::string> Project::activeFiles() const {
  std::vector<std::string> out;
  for (const auto& s : slices)
    if (!s.excluded) out.push_back(s.file);
  return out;
}

RegistrationParams Project::registrationParams() const {
  RegistrationParams p = params;
  p.reference = 0;
  for (int i = 0; i < reference && i < int(slices.size()); ++i)
    if (!slices[i].excluded) ++p.reference;
  return p;
}

std::vector<RoiSpec> Project::roiSpecs() const {
  std::vector<RoiSpec> out;
  for (const auto& r : rois) out.push_back({r.name, r.box0});
  return out;
}

void Project::setResult(const StackRegistration& reg, const std::vector<std::vector<double>>& dicePerRoi,
                        const std::optional<RegistrationParams>& ranWith) {
  ProjectResult r;
  r.params = ranWith ? *ranWith : registrationParams();
  r.params.reference = reg.reference;
  r.transforms = transformsToJson(reg, r.params);
  r.report = reportToJson(reg);
  r.registration = std::make_shared<const StackRegistration>(reg);
  r.dicePerRoi = dicePerRoi;
  result = std::move(r);
}

bool isColourHex(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') return false;
  for (size_t i = 1; i < 7; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

std::vector<std::string> Project::validate() const {
  std::vector<std::string> out;
  if (reference < 0 || reference >= int(slices.size()))
    out.push_back("reference: must index a slice (0.." + std::to_string(int(slices.size()) - 1) + "), got " +
                  std::to_string(reference));
  else if (slices[reference].excluded) out.push_back("reference: slice " + std::to_string(reference) + " is excluded");
  for (size_t i = 0; i < slices.size(); ++i)
    if (slices[i].file.empty()) out.push_back("slices[" + std::to_string(i) + "].file: empty");
  for (size_t i = 0; i < rois.size(); ++i) {
    const std::string f = "rois[" + std::to_string(i) + "]";
    if (!isColourHex(rois[i].colour)) out.push_back(f + ".colour: must be \"#rrggbb\", got \"" + rois[i].colour + "\"");
    if (rois[i].box0.width <= 0 || rois[i].box0.height <= 0) out.push_back(f + ".box: width and height must be > 0");
  }
  for (const auto& p : registrationParams().validate()) out.push_back("params." + p);
  return out;
}

Json projectToJson(const Project& p) {
  Json slices = Json::array();
  for (const auto& s : p.slices) slices.push_back({{"file", pathToJson(s.file)}, {"excluded", s.excluded}});
  Json rois = Json::array();
  for (const auto& r : p.rois) rois.push_back({{"name", r.name}, {"box", rectToJson(r.box0)}, {"colour", r.colour}});
  Json j = {{"format", "wsistack-project"},
            {"format_version", Project::kFormatVersion},
            {"slices", slices},
            {"reference", p.reference},
            {"rois", rois},
            {"params", p.registrationParams()}};
  if (p.result) {
    j["result"] = {{"transforms", p.result->transforms}, {"report", p.result->report}};
    if (!p.result->dicePerRoi.empty()) j["result"]["dice"] = diceToJson(p.result->dicePerRoi);
    if (!p.result->lumen.empty()) j["result"]["lumen"] = lumenToJson(p.result->lumen);
  }
  return j;
}

Project projectFromJson(const Json& j, const std::string& subject, const std::string& baseDir) {
  const Reader rd(subject);
  readHeader(rd, j);
  Project p;
  p.slices = readSlices(rd, j, baseDir);
  p.reference = rd.integer(rd.at(j, "reference", ""), "reference");
  p.rois = readRois(rd, j);
  p.params = readParams(rd, j);
  p.result = readResult(rd, j, p.registrationParams());
  if (const auto problems = p.validate(); !problems.empty()) rd.failProblem(problems.front());
  return p;
}

void saveProject(const std::string& path, const Project& p) {
  if (const auto problems = p.validate(); !problems.empty())
    throw UsageError(path, "invalid project: " + problems.front());
  writeJsonFile(path, projectToJson(p));
}

Project loadProject(const std::string& path) {
  Json j;
  try {
    j = readJsonFile(path);
  } catch (const nlohmann::json::exception& e) {  // e.g. number overflow (out_of_range), not a parse_error
    throw IoError(path, std::string("not valid JSON: ") + e.what());
  }
  const std::string base = std::filesystem::path(path).parent_path().string();
  return projectFromJson(j, path, base.empty() ? "." : base);
}

}  // namespace wsi
