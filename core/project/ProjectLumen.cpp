#include "core/project/ProjectLumen.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/common/JsonShape.h"
#include "core/lumen/LumenDice.h"

namespace wsi {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

const char* kOrigins[] = {"segmented", "imported", "drawn"};

Json sectionToJson(const cv::Mat& mask) {
  if (mask.empty()) return Json();
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", mask, png)) throw IoError("project", "cannot encode a lumen mask as PNG");
  return toBase64(png);
}

class LumenReader {
 public:
  LumenReader(std::string subject, size_t sections) : m_subject(std::move(subject)), m_sections(sections) {}
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw IoError(m_subject, field + ": " + reason);
  }
  const Json& at(const Json& obj, const char* key, const std::string& field) const {
    if (!obj.is_object() || !obj.contains(key)) fail(field + "." + key, "missing");
    return obj[key];
  }
  double positive(const Json& v, const std::string& field) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0)
      fail(field, "must be a number > 0, got " + v.dump());
    return v.get<double>();
  }
  cv::Mat section(const Json& v, const std::string& field, cv::Size size) const {
    if (v.is_null()) return {};
    std::vector<unsigned char> png;
    if (!v.is_string() || !fromBase64(v.get<std::string>(), png)) fail(field, "must be base64 PNG data or null");
    cv::Mat mask = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) fail(field, "not a readable PNG");
    if (mask.size() != size)
      fail(field, "the mask is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) + ", the ROI frame " +
                      std::to_string(size.width) + "x" + std::to_string(size.height));
    return mask > 0;  // 0/255
  }
  ProjectLumen entry(const Json& e, const std::string& f) const {
    ProjectLumen out;
    RegisteredMasks& m = out.masks;
    const Json& roi = at(e, "roi", f);
    if (!roi.is_string()) fail(f + ".roi", "must be a string");
    m.roiName = roi.get<std::string>();
    try {
      m.box0 = rectFromJson(at(e, "box", f), f + ".box");
    } catch (const UsageError& err) {
      fail(f + ".box", err.reason());
    }
    m.downsample = positive(at(e, "downsample", f), f + ".downsample");
    if (e.contains("mpp")) {
      const Json& mpp = e["mpp"];
      if (!mpp.is_array() || mpp.size() != 2 || !mpp[0].is_number() || !mpp[1].is_number())
        fail(f + ".mpp", "must be [x, y]");
      m.mppX = mpp[0].get<double>();
      m.mppY = mpp[1].get<double>();
    }
    if (e.contains("origin")) {
      out.origin = e["origin"].is_string() ? e["origin"].get<std::string>() : std::string();
      if (std::find(std::begin(kOrigins), std::end(kOrigins), out.origin) == std::end(kOrigins))
        fail(f + ".origin", "must be \"segmented\", \"imported\" or \"drawn\", got " + e["origin"].dump());
    }
    if (e.contains("edited")) {
      if (!e["edited"].is_boolean()) fail(f + ".edited", "must be true or false");
      out.edited = e["edited"].get<bool>();
    }
    if (e.contains("notes"))
      for (const Json& n : e["notes"]) out.notes.push_back(n.is_string() ? n.get<std::string>() : n.dump());
    const Json& sections = at(e, "sections", f);
    if (!sections.is_array() || sections.size() != m_sections)
      fail(f + ".sections", "must hold one entry per slice of the result (" + std::to_string(m_sections) + ")");
    for (size_t k = 0; k < sections.size(); ++k)
      m.sections.push_back(section(sections[k], f + ".sections[" + std::to_string(k) + "]", m.maskSize()));
    return out;
  }

 private:
  std::string m_subject;
  size_t m_sections;
};

}  // namespace

std::string toBase64(const std::vector<unsigned char>& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (unsigned(bytes[i]) << 16) | (i + 1 < bytes.size() ? unsigned(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? unsigned(bytes[i + 2]) : 0u);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

bool fromBase64(const std::string& text, std::vector<unsigned char>& bytes) {
  bytes.clear();
  if (text.size() % 4 != 0) return false;
  for (size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    if (pad == 1 && text[i + 2] == '=') return false;  // "x=y=" is not padding
    unsigned n = 0;
    for (int k = 0; k < 4; ++k) {
      const int v = k >= 4 - pad ? 0 : sextet(text[i + size_t(k)]);
      if (v < 0) return false;
      n = (n << 6) | unsigned(v);
    }
    bytes.push_back(static_cast<unsigned char>(n >> 16));
    if (pad < 2) bytes.push_back(static_cast<unsigned char>(n >> 8));
    if (pad < 1) bytes.push_back(static_cast<unsigned char>(n));
  }
  return true;
}

Json lumenToJson(const std::vector<ProjectLumen>& lumen) {
  Json out = Json::array();
  for (const ProjectLumen& l : lumen) {
    const RegisteredMasks& m = l.masks;
    Json sections = Json::array(), dice = Json::array();
    for (const cv::Mat& s : m.sections) sections.push_back(sectionToJson(s));
    for (double d : consecutiveDice(m).pairDice) dice.push_back(std::isfinite(d) ? Json(d) : Json());
    Json e = {
        {"roi", m.roiName},   {"box", rectToJson(m.box0)}, {"downsample", m.downsample}, {"mpp", {m.mppX, m.mppY}},
        {"origin", l.origin}, {"edited", l.edited},        {"sections", sections},       {"dice", dice}};
    if (!l.notes.empty()) e["notes"] = l.notes;
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ProjectLumen> lumenFromJson(const Json& j, size_t sections, const std::string& subject) {
  const LumenReader rd(subject, sections);
  if (!j.is_array()) rd.fail("lumen", "must be a list");
  std::vector<ProjectLumen> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(rd.entry(j[i], "lumen[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace wsi
