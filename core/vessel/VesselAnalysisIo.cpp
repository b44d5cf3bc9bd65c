#include "core/vessel/VesselAnalysisIo.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace wsi {
namespace {

double rounded(double v, double q = 1000) { return std::round(v * q) / q; }
Json number(double v) { return std::isfinite(v) ? Json(rounded(v)) : Json(nullptr); }

struct UnitKeys {
  std::string len, area, vol;
  double zScale = 1;  // output z = z · zScale
};

UnitKeys keys(const VesselAnalysis& a) {
  if (a.units.micrometres) return {"_um", "_um2", "_um3", 1};
  return {"_px", "_px2", "_px3", 1.0 / a.units.zPerSection};
}

Json point3(const Eigen::Vector3d& p, double zScale) {
  return Json::array({rounded(p.x()), rounded(p.y()), rounded(p.z() * zScale)});
}

Json branchesJson(const VesselAnalysis& a, const UnitKeys& k) {
  Json out = Json::array();
  size_t first = 0;
  for (const auto& b : a.branches) {
    out.push_back({{"id", b.id},
                   {"parent", b.parent},
                   {"start", toString(b.startKind)},
                   {"end", toString(b.endKind)},
                   {"length" + k.len, number(b.length)},
                   {"mean_radius" + k.len, number(b.meanRadius)},
                   {"min_radius" + k.len, number(b.minRadius)},
                   {"max_radius" + k.len, number(b.maxRadius)},
                   {"first", first},
                   {"count", b.points.size()}});
    first += b.points.size();
  }
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvNumber(double v) { return std::isfinite(v) ? readableNumber(v, 6) : std::string(); }

}  // namespace

std::string readableNumber(double v, int digits) {
  if (!std::isfinite(v)) return "";
  if (v == 0) return "0";
  const int magnitude = int(std::floor(std::log10(std::abs(v))));
  const int decimals = std::max(0, digits - 1 - magnitude);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

Json vesselAnalysisToJson(const VesselAnalysis& a) {
  const UnitKeys k = keys(a);
  Json bp = Json::array(), line = Json::array();
  for (const auto& p : a.branchPoints) bp.push_back(point3(p, k.zScale));
  for (const auto& p : a.centreline()) {
    Json q = point3(p.position, k.zScale);
    q.push_back(rounded(p.radius));
    line.push_back(q);
  }
  return {{"roi", a.roiName},
          {"status", toString(a.status)},
          {"message", a.message},
          {"units", a.units.micrometres ? "um" : "px"},
          {"z_unit", a.units.micrometres ? "um" : "section"},
          {"mpp", a.units.micrometres ? Json::array({a.mppX, a.mppY}) : Json(nullptr)},
          {"section_thickness_um", a.sectionThicknessUm},
          {"length" + k.len, number(a.length)},
          {"trunk_length" + k.len, number(a.trunkLength)},
          {"chord" + k.len, number(a.chord)},
          {"tortuosity", number(a.tortuosity)},
          {"volume" + k.vol, number(a.volume)},
          {"surface" + k.area, number(a.surface)},
          {"mean_radius" + k.len, number(a.meanRadius)},
          {"min_radius" + k.len, number(a.minRadius)},
          {"max_radius" + k.len, number(a.maxRadius)},
          {"branch_points", bp},
          {"branches", branchesJson(a, k)},
          {"trunk", a.trunk},
          {"centreline", line},
          {"sections", {{"first", a.firstSection + 1}, {"last", a.lastSection + 1}}},
          {"openings", a.openings},
          {"blind_ends", a.blindEnds},
          {"pruned_branches", a.prunedBranches},
          {"lumen_pieces", a.components},
          {"voxels", a.voxels},
          {"notes", a.notes}};
}

Json vesselAnalysesToJson(const std::vector<VesselAnalysis>& rois, const VesselAnalysisParams& params) {
  Json arr = Json::array();
  for (const auto& a : rois) arr.push_back(vesselAnalysisToJson(a));
  return {{"format", "wsistack-vessel-analysis"}, {"format_version", 1}, {"params", Json(params)}, {"rois", arr}};
}

std::string vesselFiguresCsv(const std::vector<VesselAnalysis>& rois) {
  std::ostringstream s;
  s << "roi,status,units,length,trunk_length,chord,tortuosity,volume,surface,mean_radius,min_radius,max_radius,"
       "branch_points,branches,first_section,last_section\n";
  for (const auto& a : rois)
    s << csvField(a.roiName) << ',' << toString(a.status) << ',' << (a.units.micrometres ? "um" : "px") << ','
      << csvNumber(a.length) << ',' << csvNumber(a.trunkLength) << ',' << csvNumber(a.chord) << ','
      << csvNumber(a.tortuosity) << ',' << csvNumber(a.volume) << ',' << csvNumber(a.surface) << ','
      << csvNumber(a.meanRadius) << ',' << csvNumber(a.minRadius) << ',' << csvNumber(a.maxRadius) << ','
      << a.branchPoints.size() << ',' << a.branches.size() << ',' << a.firstSection + 1 << ',' << a.lastSection + 1
      << '\n';
  return s.str();
}

std::string centrelineCsv(const std::vector<VesselAnalysis>& rois) {
  std::ostringstream s;
  s << "roi,units,branch,point,x,y,z,radius,diameter,distance\n";
  for (const auto& a : rois) {
    const double zs = keys(a).zScale;
    for (const auto& b : a.branches) {
      double along = 0;
      for (size_t i = 0; i < b.points.size(); ++i) {
        const auto& p = b.points[i];
        if (i > 0) along += (p.position - b.points[i - 1].position).norm();
        s << csvField(a.roiName) << ',' << (a.units.micrometres ? "um" : "px") << ',' << b.id << ',' << i + 1 << ','
          << csvNumber(p.position.x()) << ',' << csvNumber(p.position.y()) << ',' << csvNumber(p.position.z() * zs)
          << ',' << csvNumber(p.radius) << ',' << csvNumber(2 * p.radius) << ',' << csvNumber(along) << '\n';
      }
    }
  }
  return s.str();
}

std::vector<std::string> writeVesselAnalyses(const std::string& jsonPath, const std::vector<VesselAnalysis>& rois,
                                             const VesselAnalysisParams& params, const Json& extra) {
  std::string stem = jsonPath;
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, ".json") == 0) stem.resize(stem.size() - 5);
  Json j = vesselAnalysesToJson(rois, params);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  const std::vector<std::string> paths = {stem + ".csv", stem + "-centreline.csv", jsonPath};
  writeTextFilesTogether(
      {{paths[0], vesselFiguresCsv(rois)}, {paths[1], centrelineCsv(rois)}, {paths[2], dumpJson(j)}});
  return paths;
}

}  // namespace wsi
