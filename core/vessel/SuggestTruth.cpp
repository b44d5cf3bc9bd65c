#include "core/vessel/SuggestTruth.h"

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"

namespace wsi {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finds(const VesselSuggestion& s, const TrueLumen& t) {
  return cv::norm(s.centre0 - t.centre) < std::max(s.radiusPx, t.radiusPx);
}

}  // namespace

SuggestTruthScore scoreSuggestions(const SuggestResult& r, const GroundTruth& truth, int section, double minRadiusPx) {
  SuggestTruthScore out;
  out.section = section;
  out.minRadiusPx = minRadiusPx;
  for (const auto& v : truth.sections.at(size_t(section)).vessels) {
    const cv::Mat m = cv::imread(v.maskPath, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw IoError(v.maskPath, "cannot read the ground-truth lumen mask");
    const cv::Moments mo = cv::moments(m, true);
    if (mo.m00 <= 0) continue;
    out.lumens.push_back({v.id,
                          {v.maskOffset.x + mo.m10 / mo.m00, v.maskOffset.y + mo.m01 / mo.m00},
                          std::sqrt(mo.m00 / kPi),
                          v.contentFraction,
                          0});
  }
  for (size_t k = 0; k < r.suggestions.size(); ++k) {
    bool ok = false;
    for (auto& t : out.lumens)
      if (finds(r.suggestions[k], t)) {
        ok = true;
        if (!t.foundBy) t.foundBy = int(k) + 1;
      }
    out.right.push_back(ok);
    out.rightCount += ok;
  }
  for (const auto& t : out.lumens) {
    if (t.radiusPx < minRadiusPx) continue;
    ++out.sought, out.found += t.foundBy > 0;
    if (t.contentFraction >= 0.5) ++out.soughtWithContent, out.foundWithContent += t.foundBy > 0;
  }
  return out;
}

int truthSectionOf(const GroundTruth& truth, const std::string& slidePath) {
  std::error_code ec;
  for (size_t i = 0; i < truth.sections.size(); ++i)
    if (std::filesystem::equivalent(truth.sections[i].file, slidePath, ec)) return int(i);
  return -1;
}

Json suggestTruthToJson(const SuggestTruthScore& s) {
  Json lumens = Json::array();
  for (const auto& t : s.lumens)
    lumens.push_back({{"id", t.id},
                      {"centre", {t.centre.x, t.centre.y}},
                      {"radius_px", t.radiusPx},
                      {"content_fraction", t.contentFraction},
                      {"sought", t.radiusPx >= s.minRadiusPx},
                      {"found_by", t.foundBy}});
  return {{"section", s.section},
          {"min_radius_px", s.minRadiusPx},
          {"lumens", lumens},
          {"right", s.right},
          {"sought", s.sought},
          {"found", s.found},
          {"sought_with_content", s.soughtWithContent},
          {"found_with_content", s.foundWithContent},
          {"suggestions_right", s.rightCount},
          {"suggestions", int(s.right.size())}};
}

}  // namespace wsi
