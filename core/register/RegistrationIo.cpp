#include "core/register/RegistrationIo.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/Error.h"
#include "core/register/TransformPlausibility.h"

namespace wsi {
namespace {

Json levelToJson(const LevelResult& l) {
  return {{"level", l.level},
          {"keypoints_fixed", l.keypointsFixed},
          {"keypoints_moving", l.keypointsMoving},
          {"matches", l.matches},
          {"proposals", l.proposals},
          {"chosen", l.chosen},
          {"cost_before", l.costBefore},
          {"cost_after", l.costAfter},
          {"agreement", l.agreement},
          {"sharpness", l.sharpness},
          {"status", toString(l.status)},
          {"message", l.message},
          {"issue", toString(l.issue)},
          {"fixed_reused", l.fixedReused},
          {"render_seconds", l.renderSeconds},
          {"describe_seconds", l.describeSeconds},
          {"select_seconds", l.selectSeconds}};
}

Json pairToJson(const StackRegistration& reg, const PairReport& p) {
  Json j = {{"fixed", p.fixed},
            {"moving", p.moving},
            {"status", toString(p.status)},
            {"message", p.message},
            {"low_whole_confidence", p.lowWholeConfidence},
            {"prepare_seconds", p.prepareSeconds},
            {"whole_tissue",
             {{"status", toString(p.whole.status)},
              {"angle_deg", p.whole.angleDeg},
              {"ssd", p.whole.ssd},
              {"confidence", p.whole.confidence},
              {"path", p.whole.path},
              {"model", p.whole.model},
              {"metric", p.whole.metric},
              {"score", p.whole.score},
              {"top_score", p.whole.topScore},
              {"rival_score", p.whole.rivalScore},
              {"candidates", p.whole.candidates},
              {"seconds", p.whole.seconds},
              {"message", p.whole.message}}}};
  Json rois = Json::array();
  for (size_t r = 0; r < p.regional.size() || r < p.fine.size(); ++r) {
    Json jr = {{"roi", reg.rois[r].name}};
    if (r < p.regional.size()) {
      const RegionalResult& rr = p.regional[r];
      Json levels = Json::array();
      for (const auto& l : rr.levels) levels.push_back(levelToJson(l));
      jr["regional"] = {
          {"status", toString(rr.status)}, {"confidence", rr.confidence}, {"seconds", rr.seconds}, {"levels", levels}};
      if (rr.context0.area() > 0) jr["regional"]["context_box"] = rectToJson(rr.context0);
      if (rr.misfit.known())
        jr["regional"]["misfit"] = {{"centre_px", finiteOrNull(rr.misfit.centrePx)},
                                    {"median_px", rr.misfit.medianPx},
                                    {"max_px", rr.misfit.maxPx},
                                    {"second_px", finiteOrNull(rr.misfit.secondPx)},
                                    {"blocks", rr.misfit.blocks},
                                    {"level_ds", rr.misfit.levelDs}};
    }
    if (r < p.stack.size()) {
      const StackCheck& c = p.stack[r];
      jr["stack"] = {{"skip_fixed", c.skipFixed},
                     {"skip_status", toString(c.skipStatus)},
                     {"skip_seconds", c.skipSeconds},
                     {"skip_matrix", transformToJson(c.skipToRef)},
                     {"residual_px", c.residualPx},
                     {"skip_residual_px", c.skipResidualPx},
                     {"skip_fine_status", toString(c.skipFineStatus)}};
    }
    if (r < p.fine.size())
      jr["fine"] = {{"status", toString(p.fine[r].status)},
                    {"mi_before", p.fine[r].miBefore},
                    {"mi_after", p.fine[r].miAfter},
                    {"stain_cost_before", finiteOrNull(p.fine[r].stainCostBefore)},
                    {"stain_cost_after", finiteOrNull(p.fine[r].stainCostAfter)},
                    {"seconds", p.fine[r].seconds},
                    {"message", p.fine[r].message}};
    if (r < p.tissue.size() && p.tissue[r].status != StageStatus::Skipped)
      jr["tissue_check"] = {{"status", toString(p.tissue[r].status)},
                            {"shift_px", finiteOrNull(p.tissue[r].shiftPx)},
                            {"flagged", p.tissue[r].flagged},
                            {"seconds", p.tissue[r].seconds},
                            {"message", p.tissue[r].message}};
    rois.push_back(jr);
  }
  j["rois"] = rois;
  return j;
}

const PairReport* pairOf(const StackRegistration& reg, int slice) {
  for (const auto& p : reg.pairs)
    if (p.moving == slice) return &p;
  return nullptr;
}

// The confidence transforms.json gives ROI `r` of slice `i` (moved by pair `p`, null for the reference).
double placementConfidence(const StackRegistration& reg, const PairReport* p, size_t r, size_t i) {
  if (i == size_t(reg.reference)) return 1.0;
  if (p && r < p->regional.size()) return p->regional[r].confidence;
  return p ? p->whole.confidence : 0.0;
}

// The slide extent the translation bound is measured in (core/register/TransformPlausibility.h).
double slideExtentOf(const std::vector<RoiSpec>& rois) {
  double extent = kLargestSlidePx;
  for (const auto& r : rois)
    extent = std::max({extent, double(r.box0.x) + r.box0.width, double(r.box0.y) + r.box0.height});
  return extent;
}

// One matrix of transforms.json: a 3x3 array of finite numbers that a registration can produce;
// IoError naming the file and the field otherwise.
Transform storedMatrix(const Json& j, const std::string& subject, const std::string& field, double extentPx) {
  Transform t;
  try {
    t = transformFromJson(j, subject);
  } catch (const UsageError& e) {
    throw IoError(subject, "transforms." + field + ": " + e.reason());
  }
  const std::string problem = transformProblem(t, extentPx);
  if (!problem.empty()) throw IoError(subject, "transforms." + field + ": " + problem);
  return t;
}

// A slice's level-0 size [w, h]: positive and at most the largest slide we accept.
cv::Size storedSize(const Json& j, const std::string& subject, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() || !j[1].is_number_integer())
    throw IoError(subject, "transforms." + field + ": must be [width, height] in px");
  const long long w = j[0].get<long long>(), h = j[1].get<long long>();
  if (w <= 0 || h <= 0 || w > kLargestSlidePx || h > kLargestSlidePx)
    throw IoError(subject,
                  "transforms." + field + ": " + std::to_string(w) + "x" + std::to_string(h) + " is not a slide size");
  return {int(w), int(h)};
}

}  // namespace

StackTransforms storedTransforms(const StackRegistration& reg) {
  StackTransforms t = reg;
  t.roiOk.assign(reg.rois.size(), std::vector<bool>(reg.files.size(), true));
  t.roiConfidence.assign(reg.rois.size(), std::vector<double>(reg.files.size(), 1.0));
  for (size_t i = 0; i < reg.files.size(); ++i) {
    const PairReport* p = pairOf(reg, int(i));
    for (size_t r = 0; r < reg.rois.size(); ++r) {
      t.roiOk[r][i] = !p || p->status == StageStatus::Ok;
      t.roiConfidence[r][i] = placementConfidence(reg, p, r, i);
    }
  }
  return t;
}

Json transformsToJson(const StackRegistration& reg, const RegistrationParams& params) {
  Json slices = Json::array();
  for (size_t i = 0; i < reg.files.size(); ++i) {
    const PairReport* p = pairOf(reg, int(i));
    Json s = {{"index", i},
              {"file", pathToJson(reg.files[i])},
              {"status", toString(reg.sliceStatus[i])},
              {"whole_tissue", transformToJson(reg.wholeToRef[i])}};
    if (i < reg.sizes0.size() && reg.sizes0[i].area() > 0) s["size"] = {reg.sizes0[i].width, reg.sizes0[i].height};
    Json rois = Json::array();
    for (size_t r = 0; r < reg.rois.size(); ++r) {
      const double conf = placementConfidence(reg, p, r, i);
      rois.push_back({{"roi", reg.rois[r].name},
                      {"regional", transformToJson(reg.regionalToRef[r][i])},
                      {"matrix", transformToJson(reg.finalToRef[r][i])},
                      {"status", p ? toString(p->status) : "reference"},
                      {"confidence", conf}});
    }
    s["rois"] = rois;
    slices.push_back(s);
  }
  Json rois = Json::array();
  for (const auto& r : reg.rois) rois.push_back({{"name", r.name}, {"box", rectToJson(r.box0)}});
  return {{"format", "wsistack-transforms"},
          {"format_version", 1},
          {"convention", "3x3 matrices map level-0 px of each slice into level-0 px of the reference slice"},
          {"reference", reg.reference},
          {"rois", rois},
          {"slices", slices},
          {"params", params}};
}

Json reportToJson(const StackRegistration& reg) {
  Json pairs = Json::array();
  for (const auto& p : reg.pairs) pairs.push_back(pairToJson(reg, p));
  return {{"reference", reg.reference}, {"seconds", reg.seconds}, {"pairs", pairs}};
}

std::string reportToCsv(const StackRegistration& reg) {
  std::ostringstream s;
  s << "fixed,moving,roi,pair_status,whole_status,whole_angle_deg,whole_seconds,prepare_seconds,regional_status,"
       "regional_confidence,matches_per_level,regional_seconds,fine_status,fine_seconds\n";
  for (const auto& p : reg.pairs) {
    for (size_t r = 0; r < std::max<size_t>(1, reg.rois.size()); ++r) {
      s << p.fixed << ',' << p.moving << ',' << (r < reg.rois.size() ? reg.rois[r].name : "") << ','
        << toString(p.status) << ',' << toString(p.whole.status) << ',' << p.whole.angleDeg << ',' << p.whole.seconds
        << ',' << p.prepareSeconds << ',';
      if (r < p.regional.size()) {
        std::string m;
        for (const auto& l : p.regional[r].levels) m += (m.empty() ? "" : "|") + std::to_string(l.matches);
        s << toString(p.regional[r].status) << ',' << p.regional[r].confidence << ',' << m << ','
          << p.regional[r].seconds << ',';
      } else {
        s << "skipped,,,,";
      }
      if (r < p.fine.size()) s << toString(p.fine[r].status) << ',' << p.fine[r].seconds;
      else s << "skipped,";
      s << '\n';
    }
  }
  return s.str();
}

StackTransforms transformsFromJson(const Json& j, const std::string& subject) {
  StackTransforms t;
  try {
    if (!j.is_object()) throw IoError(subject, "transforms: must be an object");
    t.reference = j.at("reference").get<int>();
    for (const auto& r : j.at("rois")) t.rois.push_back({r.at("name"), rectFromJson(r.at("box"), subject)});
    t.regionalToRef.resize(t.rois.size());
    t.finalToRef.resize(t.rois.size());
    t.roiOk.resize(t.rois.size());
    t.roiConfidence.resize(t.rois.size());
    const double extent = slideExtentOf(t.rois);
    const Json& slices = j.at("slices");
    for (size_t i = 0; i < slices.size(); ++i) {
      const Json& s = slices[i];
      const std::string field = "slices[" + std::to_string(i) + "]";
      t.files.push_back(pathFromJson(s.at("file"), subject));
      t.wholeToRef.push_back(storedMatrix(s.at("whole_tissue"), subject, field + ".whole_tissue", extent));
      t.sizes0.push_back(s.contains("size") ? storedSize(s.at("size"), subject, field + ".size") : cv::Size());
      const auto& rois = s.at("rois");
      if (rois.size() != t.rois.size()) throw IoError(subject, "transforms: a slice lists a different number of ROIs");
      for (size_t r = 0; r < rois.size(); ++r) {
        const std::string roiField = field + ".rois[" + std::to_string(r) + "]";
        t.regionalToRef[r].push_back(storedMatrix(rois[r].at("regional"), subject, roiField + ".regional", extent));
        t.finalToRef[r].push_back(storedMatrix(rois[r].at("matrix"), subject, roiField + ".matrix", extent));
        const std::string status = rois[r].value("status", std::string("ok"));
        t.roiOk[r].push_back(status == "ok" || status == "reference");
        const double conf = rois[r].value("confidence", 1.0);
        if (!std::isfinite(conf)) throw IoError(subject, "transforms." + roiField + ".confidence: not a number");
        t.roiConfidence[r].push_back(conf);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(subject, std::string("transforms: malformed: ") + e.what());
  } catch (const UsageError& e) {
    throw IoError(subject, "transforms: " + e.reason());
  }
  if (t.reference < 0 || t.reference >= int(t.files.size()))
    throw IoError(subject, "transforms.reference: out of range");
  return t;
}

StackTransforms readTransformsJson(const std::string& path) { return transformsFromJson(readJsonFile(path), path); }

void writeRegistration(const std::string& dir, const StackRegistration& reg, const RegistrationParams& params) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create output folder: " + ec.message());
  const std::filesystem::path d(dir);
  // All four or none replace an earlier run's; transforms.json last: it marks a complete result.
  writeTextFilesTogether({{(d / "params.json").string(), dumpJson(Json(params))},
                          {(d / "report.json").string(), dumpJson(reportToJson(reg))},
                          {(d / "report.csv").string(), reportToCsv(reg)},
                          {(d / "transforms.json").string(), dumpJson(transformsToJson(reg, params))}});
}

}  // namespace wsi
