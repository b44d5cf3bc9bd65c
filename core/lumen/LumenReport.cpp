#include "core/lumen/LumenReport.h"

#include <algorithm>
#include <cstdio>

#include "core/metrics/Dice.h"

namespace wsi {

std::string toString(LumenStatus s) {
  switch (s) {
    case LumenStatus::Ok: return "ok";
    case LumenStatus::Flagged: return "flagged";
    case LumenStatus::None: return "none";
    case LumenStatus::Unreadable: return "unreadable";
  }
  return "?";
}

std::string LumenSectionReport::text() const {
  if (status == LumenStatus::None || status == LumenStatus::Unreadable) return toString(status) + ": " + how;
  char line[200];
  std::snprintf(line, sizeof line, "%s (%s), area %.0f px, solidity %.2f, contrast %.2f, threshold %.3f",
                toString(status).c_str(), how.c_str(), shape.area, shape.solidity, contrast, threshold);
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

void flagSections(std::vector<LumenSectionReport>& sections, const FlagLimits& limits) {
  for (auto& r : sections)
    if (hasMask(r)) {  // from scratch: the flags follow from the data alone
      r.flags.clear();
      r.status = LumenStatus::Ok;
      flagShape(r, limits);
    }
  const int n = int(sections.size());
  std::vector<double> areas(sections.size(), 0);
  for (int k = 0; k < n; ++k) areas[size_t(k)] = hasMask(sections[size_t(k)]) ? sections[size_t(k)].shape.area : 0;
  for (int k = 0; k < n; ++k) {
    if (!hasMask(sections[size_t(k)])) continue;
    // The section and up to two with a mask on each side; their median (robust to one leaking
    // neighbour) or, with only one neighbour, that neighbour's area.
    std::vector<double> near = {areas[size_t(k)]};
    for (int j = k - 1, found = 0; j >= 0 && found < 2; --j)
      if (areas[size_t(j)] > 0) near.push_back(areas[size_t(j)]), ++found;
    for (int j = k + 1, found = 0; j < n && found < 2; ++j)
      if (areas[size_t(j)] > 0) near.push_back(areas[size_t(j)]), ++found;
    if (near.size() < 2) continue;
    const double typical = near.size() == 2 ? near[1] : median(near);
    const double ratio = areas[size_t(k)] / typical;
    if (ratio > limits.maxAreaRatio || ratio < 1 / limits.maxAreaRatio)
      addFlag(sections[size_t(k)], fmt("area %.2f x its neighbours'", ratio));
  }
}

int flaggedCount(const std::vector<LumenSectionReport>& sections) {
  return int(std::count_if(sections.begin(), sections.end(),
                           [](const LumenSectionReport& r) { return r.status == LumenStatus::Flagged; }));
}

}  // namespace wsi
