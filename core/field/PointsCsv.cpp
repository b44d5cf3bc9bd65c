#include "core/field/PointsCsv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/Error.h"

namespace wsi {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool parseNumber(const std::string& text, double& v) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  size_t used = 0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == t.size() && std::isfinite(v);
}

}  // namespace

std::vector<Eigen::Vector2d> pointsFromCsv(const std::string& text, const std::string& subject) {
  constexpr size_t kMaxPoints = 10'000'000;
  std::istringstream in(text);
  std::string line;
  std::vector<Eigen::Vector2d> points;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line);
    if (line.empty()) continue;
    if (!header) {
      std::string h;
      for (char ch : line)
        if (ch != ' ' && ch != '\t' && ch != '"') h += char(std::tolower(static_cast<unsigned char>(ch)));
      if (h != "x,y") throw IoError(subject, "line " + std::to_string(lineNo) + ": expected the header line 'x,y'");
      header = true;
      continue;
    }
    const size_t comma = line.find(',');
    double x = 0, y = 0;
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos ||
        !parseNumber(line.substr(0, comma), x) || !parseNumber(line.substr(comma + 1), y))
      throw IoError(
          subject, "line " + std::to_string(lineNo) + ": expected two numbers 'x,y', got '" + line.substr(0, 60) + "'");
    if (points.size() == kMaxPoints) throw IoError(subject, "more than 10 million points");
    points.emplace_back(x, y);
  }
  if (!header) throw IoError(subject, "empty: expected the header line 'x,y'");
  return points;
}

std::vector<Eigen::Vector2d> readPointsCsv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IoError(path, "cannot open the point list");
  std::ostringstream s;
  s << f.rdbuf();
  return pointsFromCsv(s.str(), path);
}

std::string pointsToCsv(const std::vector<Eigen::Vector2d>& points) {
  std::string out = "x,y\n";
  char buf[80];
  for (const auto& p : points) {
    std::snprintf(buf, sizeof buf, "%.3f,%.3f\n", p.x(), p.y());
    out += buf;
  }
  return out;
}

}  // namespace wsi
