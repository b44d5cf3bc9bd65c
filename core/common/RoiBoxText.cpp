#include "core/common/RoiBoxText.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "core/common/Error.h"

namespace wsi {
namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

}  // namespace

RoiBoxText parseRoiBoxText(const std::string& text) {
  const std::string subject = "--roi " + text;
  std::vector<std::string> parts;
  size_t start = 0;
  for (int i = 0; i < 4; ++i) {  // four numbers; what follows the fourth comma is the name
    const size_t comma = text.find(',', start);
    if (comma == std::string::npos) {
      parts.push_back(text.substr(start));
      start = std::string::npos;
      break;
    }
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  if (parts.size() < 4) throw UsageError(subject, "expected x,y,w,h[,name]");
  int v[4];
  for (int i = 0; i < 4; ++i) {
    const std::string p = trimmed(parts[size_t(i)]);
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v[i]);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size())
      throw UsageError(subject, "'" + parts[size_t(i)] + "' is not a whole number");
  }
  if (v[0] < 0 || v[1] < 0) throw UsageError(subject, "x and y must not be negative (level-0 px of the slide)");
  if (v[2] <= 0 || v[3] <= 0) throw UsageError(subject, "width and height must be positive");
  return {cv::Rect(v[0], v[1], v[2], v[3]), start == std::string::npos ? std::string() : trimmed(text.substr(start))};
}

std::string defaultRoiName(int position, const std::vector<std::string>& taken) {
  for (int n = std::max(1, position);; ++n) {
    std::string name = "ROI " + std::to_string(n);
    if (std::find(taken.begin(), taken.end(), name) == taken.end()) return name;
  }
}

std::vector<std::string> withDefaultRoiNames(std::vector<std::string> names) {
  std::vector<std::string> taken;
  for (const std::string& n : names)
    if (!n.empty()) taken.push_back(n);
  for (size_t k = 0; k < names.size(); ++k)
    if (names[k].empty()) taken.push_back(names[k] = defaultRoiName(int(k) + 1, taken));
  return names;
}

}  // namespace wsi
