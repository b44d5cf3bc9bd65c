#pragma once
// The one parser of an ROI box given as text, "x,y,w,h[,name]" (issue 16), behind both
// `wsistack-cli register --roi` and `wsistack --roi`, so that the two accept the same boxes.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace wsi {

struct RoiBoxText {
  cv::Rect box0;     // level-0 px of the reference slice
  std::string name;  // empty when the text gives none (then defaultRoiName)
};

// x, y, w, h: whole numbers (spaces around them allowed), x, y >= 0, w, h > 0. The name is the
// rest of the text after the fourth comma, trimmed (it may hold commas). UsageError("--roi TEXT",
// reason) otherwise, e.g. "'1e3' is not a whole number".
RoiBoxText parseRoiBoxText(const std::string& text);

// The name an unnamed ROI gets, in the CLI and the GUI alike: "ROI n" for the smallest n >= position
// (1-based) that no name in `taken` already has. Not translated: names are data (transforms.json,
// projects, export folders) and must not depend on the language of the session that drew the box.
std::string defaultRoiName(int position, const std::vector<std::string>& taken);
// The names of a list of boxes in order, each empty one replaced by defaultRoiName of its position,
// never repeating a name given to another box or chosen before it.
std::vector<std::string> withDefaultRoiNames(std::vector<std::string> names);

}  // namespace wsi
