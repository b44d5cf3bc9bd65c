#include "core/metrics/Evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgcodecs.hpp>

#include "core/common/Error.h"
#include "core/register/WarpedRegion.h"

namespace wsi {
namespace {

struct SectionMask {
  cv::Mat mask;
  cv::Point offset;
  cv::Point2d roiCenter;
  bool present = false;
};

std::vector<SectionMask> loadMasks(const GroundTruth& truth, const std::string& id) {
  std::vector<SectionMask> out(truth.sections.size());
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    const TruthVesselSection* v = truth.sections[i].vessel(id);
    if (!v) continue;
    out[i].mask = cv::imread(v->maskPath, cv::IMREAD_GRAYSCALE);
    if (out[i].mask.empty()) throw IoError(v->maskPath, "cannot read lumen mask");
    out[i].offset = v->maskOffset;
    out[i].roiCenter = v->roiCenter;
    out[i].present = true;
  }
  return out;
}

double maxFinite(const std::vector<double>& v) {
  double m = 0;
  for (double t : v)
    if (std::isfinite(t)) m = std::max(m, t);
  return m;
}

VariantScore score(const std::vector<SectionMask>& masks, const cv::Rect& box, int ref, const NamedTransforms& nt) {
  VariantScore s;
  s.variant = nt.first;
  const size_t n = masks.size();
  std::vector<cv::Mat> warped(n);
  // Very large boxes are scored at a downsample (at most 4096 px a side): memory stays bounded.
  const double ds = std::max(1.0, std::max(box.width, box.height) / 4096.0);
  for (size_t i = 0; i < n; ++i)
    if (masks[i].present) warped[i] = renderWarpedMask(masks[i].mask, masks[i].offset, nt.second[i], ds, box);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i + 1 < n; ++i)
    s.pairDice.push_back(warped[i].empty() || warped[i + 1].empty() ? nan : dice(warped[i], warped[i + 1]));
  for (size_t i = 0; i < n; ++i) {
    if (!masks[i].present || !masks[ref].present) {
      s.tre.push_back(nan);
      continue;
    }
    const cv::Point2d p = apply(nt.second[i], masks[i].roiCenter);
    s.tre.push_back(cv::norm(p - masks[ref].roiCenter));
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const bool ok = masks[i].present && masks[i + 1].present;
    s.pairTre.push_back(ok ? cv::norm(apply(nt.second[i + 1], masks[i + 1].roiCenter) -
                                      apply(nt.second[i], masks[i].roiCenter))
                           : nan);
  }
  s.dice = meanStd(s.pairDice);
  std::vector<double> others;
  for (size_t i = 0; i < n; ++i)
    if (int(i) != ref) others.push_back(s.tre[i]);
  s.treMedian = median(others);
  s.treMax = maxFinite(others);
  s.pairTreMedian = median(s.pairTre);
  s.pairTreMax = maxFinite(s.pairTre);
  return s;
}

}  // namespace

VesselEvaluation evaluateVessel(const GroundTruth& truth, const std::string& vesselId, const cv::Rect& roiBox, int ref,
                                const std::vector<NamedTransforms>& variants) {
  VesselEvaluation ev;
  ev.vessel = vesselId;
  const std::vector<SectionMask> masks = loadMasks(truth, vesselId);
  for (const auto& v : variants) {
    if (v.second.size() != masks.size())
      throw UsageError("evaluate", "variant " + v.first + " has " + std::to_string(v.second.size()) +
                                       " transforms for " + std::to_string(masks.size()) + " sections");
    ev.variants.push_back(score(masks, roiBox, ref, v));
  }
  return ev;
}

std::string matchVessel(const GroundTruth& truth, const std::string& name, const cv::Rect& box, int ref) {
  for (const auto& v : truth.vessels)
    if (v.id == name) return v.id;
  const cv::Point2d c(box.x + box.width / 2.0, box.y + box.height / 2.0);
  std::string best;
  double bestDist = std::numeric_limits<double>::infinity();
  for (const auto& v : truth.sections.at(ref).vessels) {
    const double d = cv::norm(v.roiCenter - c);
    if (d < bestDist) bestDist = d, best = v.id;
  }
  return best;
}

int pairsWorseThanTruth(const VariantScore& s, const VariantScore& truth, double marginPx) {
  int n = 0;
  for (size_t i = 0; i < s.pairTre.size() && i < truth.pairTre.size(); ++i)
    n += std::isfinite(s.pairTre[i]) && std::isfinite(truth.pairTre[i]) && s.pairTre[i] > truth.pairTre[i] + marginPx;
  return n;
}

}  // namespace wsi
