#include "core/metrics/RegistrationEvaluation.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/common/Error.h"

namespace wsi {
namespace {

bool differ(const std::vector<Transform>& a, const std::vector<Transform>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (!a[i].isApprox(b[i], 1e-12)) return true;
  return false;
}

std::string fmt(double v, const char* f = "%.4f") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

RegistrationEvaluation evaluateRegistration(const GroundTruth& truth, const StackTransforms& t, bool withFine) {
  if (t.files.size() != truth.sections.size())
    throw UsageError("evaluate", "the result has " + std::to_string(t.files.size()) + " slices, the ground truth " +
                                     std::to_string(truth.sections.size()));
  const size_t n = t.files.size();
  std::vector<Transform> none(n, Transform::Identity()), trueT(n);
  for (size_t i = 0; i < n; ++i) trueT[i] = truth.trueToRef(int(i), t.reference);
  RegistrationEvaluation ev;
  for (size_t r = 0; r < t.rois.size(); ++r) {
    std::vector<NamedTransforms> variants = {{"none", none}, {"whole-tissue", t.wholeToRef}};
    if (differ(t.regionalToRef[r], t.wholeToRef)) variants.push_back({"regional", t.regionalToRef[r]});
    if (withFine || differ(t.finalToRef[r], t.regionalToRef[r])) variants.push_back({"fine", t.finalToRef[r]});
    variants.push_back({"truth", trueT});
    const std::string id = matchVessel(truth, t.rois[r].name, t.rois[r].box0, t.reference);
    if (auto local = localTrueTransforms(truth, id, t.reference); !local.empty())
      variants.push_back({"truth-local", std::move(local)});
    VesselEvaluation v = evaluateVessel(truth, id, t.rois[r].box0, t.reference, variants);
    v.roi = t.rois[r].name;
    ev.vessels.push_back(std::move(v));
  }
  return ev;
}

namespace {

// A pair counts as wrong when its TRE exceeds the true rigid transforms' by more than this.
constexpr double kWorseMarginPx = 2.0;

const VariantScore* truthOf(const VesselEvaluation& v) {
  for (const auto& s : v.variants)
    if (s.variant == "truth") return &s;
  return nullptr;
}

}  // namespace

Json RegistrationEvaluation::toJson() const {
  Json out = Json::array();
  for (const auto& v : vessels) {
    Json jv = {{"roi", v.roi}, {"vessel", v.vessel}};
    for (const auto& s : v.variants)
      jv["variants"][s.variant] = {{"dice_mean", s.dice.mean},
                                   {"dice_std", s.dice.std},
                                   {"pair_dice", s.pairDice},
                                   {"tre_median_px", s.treMedian},
                                   {"tre_max_px", s.treMax},
                                   {"tre_px", s.tre},
                                   {"pair_tre_median_px", s.pairTreMedian},
                                   {"pair_tre_max_px", s.pairTreMax},
                                   {"pair_tre_px", s.pairTre},
                                   {"tilt_deg", finiteOrNull(s.tiltDeg)},
                                   {"lumen_error_median_px", finiteOrNull(s.lumenErrorMedian)},
                                   {"lumen_error_p95_px", finiteOrNull(s.lumenErrorP95)},
                                   {"lumen_error_px", finiteOrNull(s.lumenError)},
                                   {"lumen_error_local_median_px", finiteOrNull(s.lumenErrorLocalMedian)},
                                   {"lumen_error_local_p95_px", finiteOrNull(s.lumenErrorLocalP95)},
                                   {"lumen_error_local_px", finiteOrNull(s.lumenErrorLocal)},
                                   {"tissue_tre_median_px", finiteOrNull(s.tissueTreMedian)},
                                   {"tissue_tre_px", finiteOrNull(s.tissueTre)},
                                   {"tissue_pair_tre_median_px", finiteOrNull(s.tissuePairTreMedian)},
                                   {"tissue_pair_tre_px", finiteOrNull(s.tissuePairTre)}};
    if (const VariantScore* truth = truthOf(v))
      for (const auto& s : v.variants)
        if (&s != truth) {
          jv["variants"][s.variant]["pairs_worse_than_truth"] = pairsWorseThanTruth(s, *truth, kWorseMarginPx);
          jv["variants"][s.variant]["tissue_pairs_worse_than_truth"] =
              pairsWorseThanTruth(s.tissuePairTre, truth->tissuePairTre, kWorseMarginPx);
        }
    out.push_back(jv);
  }
  return {{"vessels", out}};
}

std::string RegistrationEvaluation::toCsv() const {
  std::ostringstream s;
  s << "roi,vessel,variant,pair,dice,pair_tre_px,tre_px,lumen_error_px,tissue_pair_tre_px,tissue_tre_px\n";
  for (const auto& v : vessels)
    for (const auto& sc : v.variants)
      for (size_t i = 0; i < sc.pairDice.size(); ++i)
        s << v.roi << ',' << v.vessel << ',' << sc.variant << ',' << i << "-" << i + 1 << ',' << sc.pairDice[i] << ','
          << sc.pairTre[i] << ',' << sc.tre[i + 1] << ','
          << (i + 1 < sc.lumenError.size() ? sc.lumenError[i + 1] : std::nan("")) << ',' << sc.tissuePairTre[i] << ','
          << sc.tissueTre[i + 1] << '\n';
  return s.str();
}

std::string RegistrationEvaluation::summary() const {
  std::string s;
  for (const auto& v : vessels) {
    s += "ROI " + v.roi + " (vessel " + v.vessel + "):\n";
    for (const auto& sc : v.variants)
      s += "  " + sc.variant + std::string(14 - std::min<size_t>(13, sc.variant.size()), ' ') + "Dice " +
           fmt(sc.dice.mean, "%.3f") + " ± " + fmt(sc.dice.std, "%.3f") + "   pair TRE median " +
           fmt(sc.pairTreMedian, "%.2f") + " px (max " + fmt(sc.pairTreMax, "%.2f") + ")   to reference median " +
           fmt(sc.treMedian, "%.2f") + " px (max " + fmt(sc.treMax, "%.2f") + ")" +
           (std::isfinite(sc.lumenErrorMedian) ? "   lumen centre error median " + fmt(sc.lumenErrorMedian, "%.2f") +
                                                     " px (p95 " + fmt(sc.lumenErrorP95, "%.2f") + ")"
                                               : std::string()) +
           (std::isfinite(sc.tiltDeg) ? "   tilt " + fmt(sc.tiltDeg, "%.1f") + "°" : std::string()) +
           (std::isfinite(sc.lumenErrorLocalMedian)
                ? "   lumen centre error against the tissue's own motion " + fmt(sc.lumenErrorLocalMedian, "%.2f") +
                      " px (p95 " + fmt(sc.lumenErrorLocalP95, "%.2f") + ")"
                : std::string()) +
           (std::isfinite(sc.tissuePairTreMedian) ? "   tissue pair TRE median " + fmt(sc.tissuePairTreMedian, "%.2f") +
                                                        " px (to reference " + fmt(sc.tissueTreMedian, "%.2f") + ")"
                                                  : std::string()) +
           "\n";
    const VariantScore* truth = truthOf(v);
    for (const auto& sc : v.variants)
      if (truth && (sc.variant == "regional" || sc.variant == "fine"))
        s += "  " + sc.variant + ": " + std::to_string(pairsWorseThanTruth(sc, *truth, kWorseMarginPx)) + " of " +
             std::to_string(sc.pairTre.size()) + " pairs more than 2 px worse than the true rigid transforms\n";
  }
  return s;
}

}  // namespace wsi
