#include "core/lumen/LumenReport.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/metrics/Dice.h"

namespace wsi {

std::string LumenSectionReport::text() const {
  if (status == LumenStatus::None || status == LumenStatus::Unreadable)
    return std::string(toString(status)) + ": " + how;
  char line[200];
  std::snprintf(line, sizeof line, "%s (%s), area %.0f px, solidity %.2f, contrast %.2f, threshold %.3f",
                toString(status), how.c_str(), shape.area, shape.solidity, contrast, threshold);
  std::string out = line;
  for (const auto& f : flags) out += "; " + f;
  return out;
}

Json LumenSectionReport::toJson() const {
  Json j = {{"status", toString(status)}, {"how", how}, {"flags", flags}};
  if (status == LumenStatus::Ok || status == LumenStatus::Flagged) {
    j["area_px"] = shape.area;
    j["solidity"] = shape.solidity;
    j["border_fraction"] = shape.borderFraction;
    j["contrast"] = contrast;
    j["threshold"] = threshold;
  }
  return j;
}

namespace {

bool hasMask(const LumenSectionReport& r) { return r.status == LumenStatus::Ok || r.status == LumenStatus::Flagged; }

void addFlag(LumenSectionReport& r, const std::string& flag) {
  r.flags.push_back(flag);
  r.status = LumenStatus::Flagged;
}

std::string fmt(const char* f, double v) {
  char s[96];
  std::snprintf(s, sizeof s, f, v);
  return s;
}

}  // namespace

void flagShape(LumenSectionReport& r, const FlagLimits& limits) {
  if (!hasMask(r)) return;
  if (r.shape.borderFraction > limits.maxBorderFraction)
    addFlag(r, fmt("leak: on the ROI border along %.0f%% of its outline", 100 * r.shape.borderFraction));
  if (r.shape.solidity < limits.minSolidity) addFlag(r, fmt("ragged: solidity %.2f", r.shape.solidity));
}

namespace {

// The typical value of `value` around section k: the median over the section and up to two
// sections with a mask on each side (robust to one leaking neighbour) or, with a single
// neighbour, that neighbour's value. Nothing without a neighbour.
template <class Value>
std::optional<double> typicalNear(const std::vector<LumenSectionReport>& s, int k, Value value) {
  std::vector<double> near = {value(s[size_t(k)])};
  for (int j = k - 1, found = 0; j >= 0 && found < 2; --j)
    if (hasMask(s[size_t(j)])) near.push_back(value(s[size_t(j)])), ++found;
  for (int j = k + 1, found = 0; j < int(s.size()) && found < 2; ++j)
    if (hasMask(s[size_t(j)])) near.push_back(value(s[size_t(j)])), ++found;
  if (near.size() < 2) return std::nullopt;
  return near.size() == 2 ? near[1] : median(near);
}

}  // namespace

void flagSections(std::vector<LumenSectionReport>& sections, const FlagLimits& limits) {
  for (auto& r : sections)
    if (hasMask(r)) {  // from scratch: the flags follow from the data alone
      r.flags.clear();
      r.status = LumenStatus::Ok;
      flagShape(r, limits);
    }
  const auto area = [](const LumenSectionReport& r) { return r.shape.area; };
  const auto contrast = [](const LumenSectionReport& r) { return r.contrast; };
  for (int k = 0; k < int(sections.size()); ++k) {
    LumenSectionReport& r = sections[size_t(k)];
    if (!hasMask(r)) continue;
    const std::optional<double> typicalArea = typicalNear(sections, k, area);
    if (!typicalArea) continue;
    const double ratio = r.shape.area / *typicalArea;
    const bool offArea = !withinAreaRatio(ratio, limits.maxAreaRatio);
    if (offArea) addFlag(r, fmt("area %.2f x its neighbours'", ratio));
    // A wall the stain barely shows: the outline is less sure, so a smaller area mismatch counts.
    const std::optional<double> typicalContrast = typicalNear(sections, k, contrast);
    const bool weak = typicalContrast && r.contrast * limits.maxContrastDrop < *typicalContrast;
    if (weak && !offArea && !withinAreaRatio(ratio, limits.weakWallAreaRatio))
      addFlag(r, fmt("weak wall (contrast %.2f", r.contrast) + fmt(", its neighbours' %.2f)", *typicalContrast) +
                     fmt(" and area %.2f x its neighbours'", ratio));
  }
}

int flaggedCount(const std::vector<LumenSectionReport>& sections) {
  return int(std::count_if(sections.begin(), sections.end(),
                           [](const LumenSectionReport& r) { return r.status == LumenStatus::Flagged; }));
}

}  // namespace wsi
