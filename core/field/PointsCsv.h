#pragma once
// Point lists for `wsistack-cli map`: CSV with the header line "x,y" and one point per line,
// level-0 px. docs/file-formats.md, "Point lists".
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wsi {

// Throws IoError naming the file (and the line) when it cannot be read, has no "x,y" header, or a
// line is not two finite numbers. Blank lines are skipped; more than 10 million points are refused.
std::vector<Eigen::Vector2d> readPointsCsv(const std::string& path);
// The same from text in memory; `subject` names it in errors.
std::vector<Eigen::Vector2d> pointsFromCsv(const std::string& text, const std::string& subject);
// "x,y" and one line per point, 3 decimals.
std::string pointsToCsv(const std::vector<Eigen::Vector2d>& points);

}  // namespace wsi
