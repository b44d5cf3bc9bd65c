#include "core/project/ResultJson.h"

#include "core/common/Error.h"
#include "core/register/RegistrationIo.h"

namespace wsi {
namespace {

LevelResult levelFromJson(const Json& j, const std::string& subject, const std::string& field) {
  LevelResult l;
  l.level = j.at("level").get<int>();
  l.keypointsFixed = j.at("keypoints_fixed").get<int>();
  l.keypointsMoving = j.at("keypoints_moving").get<int>();
  l.matches = j.at("matches").get<int>();
  l.proposals = j.at("proposals").get<int>();
  l.chosen = j.at("chosen").get<int>();
  l.costBefore = j.at("cost_before").get<double>();
  l.costAfter = j.at("cost_after").get<double>();
  l.agreement = j.at("agreement").get<double>();
  l.sharpness = j.value("sharpness", 0.0);
  l.status = nameInFile<StageStatus>(j.at("status").get<std::string>(), subject, field + ".status");
  l.message = j.at("message").get<std::string>();
  l.issue = nameInFile<LevelIssue>(j.value("issue", std::string("none")), subject,
                                   field + ".issue");  // absent in older files
  l.fixedReused = j.value("fixed_reused", false);
  l.renderSeconds = j.value("render_seconds", 0.0);
  l.describeSeconds = j.value("describe_seconds", 0.0);
  l.selectSeconds = j.value("select_seconds", 0.0);
  return l;
}

void roiFromJson(const Json& jr, PairReport& p, const std::string& subject, const std::string& field) {
  if (jr.contains("regional")) {
    const Json& g = jr["regional"];
    RegionalResult rr;
    rr.status = nameInFile<StageStatus>(g.at("status").get<std::string>(), subject, field + ".regional.status");
    rr.confidence = g.at("confidence").get<double>();
    rr.seconds = g.at("seconds").get<double>();
    for (size_t k = 0; k < g.at("levels").size(); ++k)
      rr.levels.push_back(
          levelFromJson(g["levels"][k], subject, field + ".regional.levels[" + std::to_string(k) + "]"));
    if (g.contains("context_box")) rr.context0 = rectFromJson(g["context_box"], subject);  // else the ROI's box
    if (g.contains("misfit")) {  // absent in older files and when no block could be measured
      const Json& m = g["misfit"];
      rr.misfit.centrePx = numberOrNan(m, "centre_px");
      rr.misfit.medianPx = m.at("median_px").get<double>();
      rr.misfit.maxPx = m.at("max_px").get<double>();
      rr.misfit.secondPx = numberOrNan(m, "second_px");
      rr.misfit.blocks = m.at("blocks").get<int>();
      rr.misfit.levelDs = m.value("level_ds", 1.0);
    }
    p.regional.push_back(std::move(rr));
  }
  if (jr.contains("stack")) {  // absent in older files and when the stack-level solution was off
    const Json& k = jr["stack"];
    StackCheck c;
    c.skipFixed = k.at("skip_fixed").get<int>();
    c.skipStatus =
        nameInFile<StageStatus>(k.at("skip_status").get<std::string>(), subject, field + ".stack.skip_status");
    c.skipSeconds = k.at("skip_seconds").get<double>();
    c.skipToRef = transformFromJson(k.at("skip_matrix"), subject);
    c.residualPx = k.at("residual_px").get<double>();
    c.skipResidualPx = k.at("skip_residual_px").get<double>();
    if (k.contains("skip_fine_status"))  // absent before the skip pairs had a fine stage
      c.skipFineStatus = nameInFile<StageStatus>(k.at("skip_fine_status").get<std::string>(), subject,
                                                 field + ".stack.skip_fine_status");
    p.stack.push_back(c);
  }
  if (jr.contains("fine")) {
    const Json& f = jr["fine"];
    FineResult fr;
    fr.status = nameInFile<StageStatus>(f.at("status").get<std::string>(), subject, field + ".fine.status");
    fr.miBefore = f.at("mi_before").get<double>();
    fr.miAfter = f.at("mi_after").get<double>();
    fr.seconds = f.at("seconds").get<double>();
    fr.message = f.at("message").get<std::string>();
    p.fine.push_back(std::move(fr));
  }
  TissueCheck tc;  // absent in older files, with the fine stage on, and when the check did not run
  if (jr.contains("tissue_check")) {
    const Json& t = jr["tissue_check"];
    tc.status = nameInFile<StageStatus>(t.at("status").get<std::string>(), subject, field + ".tissue_check.status");
    tc.shiftPx = numberOrNan(t, "shift_px");
    tc.flagged = t.at("flagged").get<bool>();
    tc.seconds = t.at("seconds").get<double>();
    tc.message = t.at("message").get<std::string>();
  }
  p.tissue.push_back(std::move(tc));
}

PairReport pairFromJson(const Json& j, const std::string& subject, const std::string& field) {
  PairReport p;
  p.fixed = j.at("fixed").get<int>();
  p.moving = j.at("moving").get<int>();
  p.status = nameInFile<StageStatus>(j.at("status").get<std::string>(), subject, field + ".status");
  p.message = j.at("message").get<std::string>();
  p.lowWholeConfidence = j.value("low_whole_confidence", false);
  p.prepareSeconds = j.at("prepare_seconds").get<double>();
  const Json& w = j.at("whole_tissue");
  p.whole.status = nameInFile<StageStatus>(w.at("status").get<std::string>(), subject, field + ".whole_tissue.status");
  p.whole.angleDeg = w.at("angle_deg").get<double>();
  p.whole.ssd = w.at("ssd").get<double>();
  p.whole.confidence = w.at("confidence").get<double>();
  p.whole.path = w.value("path", std::string());
  p.whole.model = nameInFile<PoseModel>(w.value("model", std::string("rigid")), subject, field + ".whole_tissue.model");
  p.whole.metric = w.value("metric", std::string());
  p.whole.score = w.value("score", 0.0);
  p.whole.topScore = w.value("top_score", 0.0);
  p.whole.rivalScore = w.value("rival_score", 0.0);
  p.whole.candidates = w.value("candidates", 0);
  p.whole.seconds = w.at("seconds").get<double>();
  p.whole.message = w.at("message").get<std::string>();
  const Json& rois = j.at("rois");
  for (size_t r = 0; r < rois.size(); ++r) roiFromJson(rois[r], p, subject, field + ".rois[" + std::to_string(r) + "]");
  return p;
}

}  // namespace

StackRegistration registrationFromJson(const Json& transforms, const Json& report, const std::string& subject) {
  StackRegistration reg;
  static_cast<StackTransforms&>(reg) = transformsFromJson(transforms, subject);
  reg.sizes0.assign(reg.files.size(), cv::Size());
  reg.sliceStatus.assign(reg.files.size(), StageStatus::Ok);
  try {
    const Json& slices = transforms.at("slices");
    for (size_t i = 0; i < slices.size(); ++i)
      reg.sliceStatus[i] = nameInFile<StageStatus>(slices[i].at("status").get<std::string>(), subject,
                                                   "transforms.slices[" + std::to_string(i) + "].status");
    if (report.is_null()) return reg;
    reg.seconds = report.at("seconds").get<double>();
    const Json& pairs = report.at("pairs");
    for (size_t k = 0; k < pairs.size(); ++k) {
      reg.pairs.push_back(pairFromJson(pairs[k], subject, "report.pairs[" + std::to_string(k) + "]"));
      const PairReport& p = reg.pairs.back();
      const int n = int(reg.files.size());
      if (p.fixed < 0 || p.fixed >= n || p.moving < 0 || p.moving >= n)
        throw IoError(subject, "report.pairs[" + std::to_string(k) + "]: slice index out of range");
      if (p.regional.size() > reg.rois.size() || p.fine.size() > reg.rois.size() || p.tissue.size() > reg.rois.size())
        throw IoError(subject, "report.pairs[" + std::to_string(k) + "]: more ROIs than the transforms list");
    }
  } catch (const nlohmann::json::exception& e) {
    throw IoError(subject, std::string("report: malformed: ") + e.what());
  }
  return reg;
}

}  // namespace wsi
