#pragma once
// File names of the 3D dock's exports (meshes, vessel analysis): one file per ROI beside the name
// the user chose, and the extension of the file dialog's chosen filter when none was typed.
#include <QString>
#include <string>

namespace wsi::ui {

// `path` with "_<roi>" before its extension (the ROI name made safe for a file name).
QString perRoiPath(const QString& path, const std::string& roi);
// "dir/stem" + `suffix` for `path` = "dir/stem.ext" (e.g. "-centreline.csv").
QString besidePath(const QString& path, const QString& suffix);
// `path` unchanged when it has an extension, else with the first "*.ext" of `filter` ("STL (*.stl)").
QString withFilterSuffix(const QString& path, const QString& filter);

}  // namespace wsi::ui
