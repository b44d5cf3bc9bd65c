#include "core/lumen/LumenDice.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace wsi {

RoiDice consecutiveDice(const RegisteredMasks& masks) {
  RoiDice d;
  d.roiName = masks.roiName;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i + 1 < masks.sections.size(); ++i) {
    const cv::Mat& a = masks.sections[i];
    const cv::Mat& b = masks.sections[i + 1];
    d.pairDice.push_back(a.empty() || b.empty() || a.size() != b.size() ? nan : dice(a, b));
  }
  d.stats = meanStd(d.pairDice);
  return d;
}

namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string diceToCsv(const std::vector<RoiDice>& rois) {
  std::ostringstream s;
  s.precision(6);
  s << "roi,pair,section_a,section_b,dice\n";
  for (const auto& r : rois) {
    const std::string name = csvField(r.roiName);
    for (size_t i = 0; i < r.pairDice.size(); ++i) {
      s << name << ',' << i + 1 << ',' << i + 1 << ',' << i + 2 << ',';
      if (std::isfinite(r.pairDice[i])) s << r.pairDice[i];
      s << '\n';
    }
    s << name << ",mean,,," << r.stats.mean << '\n' << name << ",std,,," << r.stats.std << '\n';
  }
  return s.str();
}

Json diceToJson(const std::vector<RoiDice>& rois) {
  Json arr = Json::array();
  for (const auto& r : rois) {
    Json pairs = Json::array();
    for (size_t i = 0; i < r.pairDice.size(); ++i)
      pairs.push_back(
          {{"a", i + 1}, {"b", i + 2}, {"dice", std::isfinite(r.pairDice[i]) ? Json(r.pairDice[i]) : Json()}});
    arr.push_back(
        {{"roi", r.roiName}, {"pairs", pairs}, {"mean", r.stats.mean}, {"std", r.stats.std}, {"count", r.stats.count}});
  }
  return {{"format", "wsistack-dice"}, {"format_version", 1}, {"rois", arr}};
}

void writeDice(const std::string& dir, const std::vector<RoiDice>& rois) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  writeTextFile((std::filesystem::path(dir) / "dice.csv").string(), diceToCsv(rois));
  writeJsonFile((std::filesystem::path(dir) / "dice.json").string(), diceToJson(rois));
}

}  // namespace wsi
