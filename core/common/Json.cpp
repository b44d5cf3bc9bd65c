#include "core/common/Json.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/common/Error.h"

namespace wsi {

Json transformToJson(const Transform& t) {
  Json j = Json::array();
  for (int r = 0; r < 3; ++r) j.push_back({t(r, 0), t(r, 1), t(r, 2)});
  return j;
}

Transform transformFromJson(const Json& j, const std::string& subject) {
  if (!j.is_array() || j.size() != 3) throw UsageError(subject, "a transform must be a 3x3 array of numbers");
  Transform t;
  for (int r = 0; r < 3; ++r) {
    if (!j[r].is_array() || j[r].size() != 3) throw UsageError(subject, "a transform must be a 3x3 array of numbers");
    for (int c = 0; c < 3; ++c) {
      if (!j[r][c].is_number()) throw UsageError(subject, "a transform must be a 3x3 array of numbers");
      t(r, c) = j[r][c].get<double>();
      if (!std::isfinite(t(r, c))) throw UsageError(subject, "transform holds a non-finite number");
    }
  }
  return t;
}

Json rectToJson(const cv::Rect& r) { return {r.x, r.y, r.width, r.height}; }

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json finiteOrNull(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(finiteOrNull(x));
  return a;
}

double numberOrNan(const Json& j, const std::string& key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? std::numeric_limits<double>::quiet_NaN() : it->get<double>();
}

cv::Rect rectFromJson(const Json& j, const std::string& subject) {
  if (!j.is_array() || j.size() != 4) throw UsageError(subject, "a box must be [x, y, width, height]");
  for (const auto& v : j)
    if (!v.is_number_integer()) throw UsageError(subject, "a box must be [x, y, width, height] in whole pixels");
  return {j[0].get<int>(), j[1].get<int>(), j[2].get<int>(), j[3].get<int>()};
}

Json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path, "cannot open file");
  try {
    return Json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and numbers out of range (1e999)
    throw IoError(path, std::string("not valid JSON: ") + e.what());
  }
}

namespace {

// Writes "<path>.part"; on failure removes it and throws IoError naming `path`.
std::string writePart(const std::string& path, const std::string& text) {
  const std::string part = path + ".part";
  std::ofstream out(part, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(path, "cannot create file");
  out << text;
  out.flush();
  if (!out) {
    out.close();
    std::remove(part.c_str());
    throw IoError(path, "write failed (disk full?)");
  }
  return part;
}

void renameIntoPlace(const std::string& part, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::remove(part.c_str());
    throw IoError(path, "cannot rename into place: " + ec.message());
  }
}

}  // namespace

void writeTextFile(const std::string& path, const std::string& text) { renameIntoPlace(writePart(path, text), path); }

void writeTextFilesTogether(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> parts;
  try {
    for (const auto& [path, text] : files) parts.push_back(writePart(path, text));
  } catch (const IoError&) {
    for (const std::string& p : parts) std::remove(p.c_str());
    throw;
  }
  if (files.empty()) return;
  std::error_code ec;
  std::filesystem::remove(files.back().first, ec);
  if (ec) {
    for (const std::string& p : parts) std::remove(p.c_str());
    throw IoError(files.back().first, "cannot replace the old file: " + ec.message());
  }
  for (size_t i = 0; i < files.size(); ++i) {
    try {
      renameIntoPlace(parts[i], files[i].first);
    } catch (const IoError&) {
      for (size_t k = i + 1; k < parts.size(); ++k) std::remove(parts[k].c_str());
      throw;
    }
  }
}

void writeJsonFile(const std::string& path, const Json& j) { writeTextFile(path, dumpJson(j)); }

std::string dumpJson(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

Json pathToJson(const std::string& path) {
  try {
    (void)Json(path).dump();  // the library's own UTF-8 check
    return path;
  } catch (const nlohmann::json::type_error&) {
  }
  static const char* digits = "0123456789abcdef";
  std::string hex;
  for (unsigned char c : path) hex += {digits[c >> 4], digits[c & 15]};
  return {{"bytes", hex},
          {"display", Json::parse(Json(path).dump(-1, ' ', false, Json::error_handler_t::replace)).get<std::string>()}};
}

std::string pathFromJson(const Json& j, const std::string& subject) {
  if (j.is_string()) return j.get<std::string>();
  const auto bytes = j.is_object() ? j.find("bytes") : j.end();
  if (!j.is_object() || bytes == j.end() || !bytes->is_string() || bytes->get<std::string>().size() % 2 != 0)
    throw IoError(subject, "a file path must be a string or {\"bytes\": hex}, got " + dumpJson(j).substr(0, 80));
  const std::string& hex = bytes->get_ref<const std::string&>();
  auto nibble = [&](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    throw IoError(subject, "a file path's \"bytes\" must be hexadecimal");
  };
  std::string path;
  for (size_t i = 0; i < hex.size(); i += 2) path += char(nibble(hex[i]) << 4 | nibble(hex[i + 1]));
  return path;
}

}  // namespace wsi
