#include "core/metrics/Evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/Error.h"
#include "core/register/WarpedRegion.h"

namespace wsi {
namespace {

struct SectionMask {
  cv::Mat mask;
  cv::Point offset;
  cv::Point2d roiCenter;
  std::vector<cv::Point2d> landmarks;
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
    out[i].landmarks = v->landmarks;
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

// Centroid of a warped mask (sampled every `ds` level-0 px from `box`'s corner) in level-0 px.
cv::Point2d centroidOf(const cv::Mat& warped, const cv::Rect& box, double ds) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (warped.empty()) return {nan, nan};
  const cv::Moments m = cv::moments(warped, true);
  if (m.m00 <= 0) return {nan, nan};
  return {box.x + ds * (m.m10 / m.m00) + (ds - 1) / 2, box.y + ds * (m.m01 / m.m00) + (ds - 1) / 2};
}

// Tilt from the section normal: least-squares x(z), y(z) through the lumen centres (Eigen).
double tiltOf(const std::vector<cv::Point2d>& centres, const std::vector<double>& zUm, double mpp) {
  std::vector<int> ok;
  for (size_t i = 0; i < centres.size() && i < zUm.size(); ++i)
    if (std::isfinite(centres[i].x)) ok.push_back(int(i));
  if (mpp <= 0 || ok.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd a(ok.size(), 2);
  Eigen::MatrixXd b(ok.size(), 2);
  for (size_t k = 0; k < ok.size(); ++k) {
    a(Eigen::Index(k), 0) = zUm[size_t(ok[k])], a(Eigen::Index(k), 1) = 1;
    b(Eigen::Index(k), 0) = centres[size_t(ok[k])].x * mpp, b(Eigen::Index(k), 1) = centres[size_t(ok[k])].y * mpp;
  }
  if (a.col(0).maxCoeff() - a.col(0).minCoeff() <= 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd slope = a.colPivHouseholderQr().solve(b);  // row 0: µm lateral per µm of depth
  return std::atan(std::hypot(slope(0, 0), slope(0, 1))) * 180 / CV_PI;
}

double percentile95(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[size_t(std::lround(0.95 * double(v.size() - 1)))];
}

// Median over the landmarks known in both sections of the distance between their registered positions.
double landmarkTre(const SectionMask& a, const Transform& ta, const SectionMask& b, const Transform& tb) {
  std::vector<double> d;
  for (size_t k = 0; k < a.landmarks.size() && k < b.landmarks.size(); ++k)
    if (std::isfinite(a.landmarks[k].x) && std::isfinite(b.landmarks[k].x))
      d.push_back(cv::norm(apply(tb, b.landmarks[k]) - apply(ta, a.landmarks[k])));
  return median(d);  // NaN when none
}

// The values of every section but the reference (the figures against the reference leave it out).
std::vector<double> butReference(const std::vector<double>& perSection, int ref) {
  std::vector<double> out;
  for (size_t i = 0; i < perSection.size(); ++i)
    if (int(i) != ref) out.push_back(perSection[i]);
  return out;
}

// Each section's distance from `reference`'s lumen centre; median and p95 over every section but `ref`.
void lumenErrors(const std::vector<cv::Point2d>& centres, const std::vector<cv::Point2d>& reference, int ref,
                 std::vector<double>& error, double& med, double& p95) {
  for (size_t i = 0; i < centres.size(); ++i)
    error.push_back(cv::norm(centres[i] - reference[i]));  // NaN where either has no lumen
  const std::vector<double> others = butReference(error, ref);
  med = median(others), p95 = percentile95(others);  // NaN when no section has a lumen
}

VariantScore score(const std::vector<SectionMask>& masks, const cv::Rect& box, int ref, const NamedTransforms& nt,
                   const std::vector<double>& zUm, double mpp) {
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
    s.pairTre.push_back(
        ok ? cv::norm(apply(nt.second[i + 1], masks[i + 1].roiCenter) - apply(nt.second[i], masks[i].roiCenter)) : nan);
  }
  for (size_t i = 0; i < n; ++i) s.tissueTre.push_back(landmarkTre(masks[ref], nt.second[ref], masks[i], nt.second[i]));
  for (size_t i = 0; i + 1 < n; ++i)
    s.tissuePairTre.push_back(landmarkTre(masks[i], nt.second[i], masks[i + 1], nt.second[i + 1]));
  for (size_t i = 0; i < n; ++i) s.lumenCentre.push_back(centroidOf(warped[i], box, ds));
  s.tiltDeg = tiltOf(s.lumenCentre, zUm, mpp);
  s.dice = meanStd(s.pairDice);
  const std::vector<double> others = butReference(s.tre, ref);
  s.tissueTreMedian = median(butReference(s.tissueTre, ref));
  s.tissuePairTreMedian = median(s.tissuePairTre);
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
  std::vector<double> zUm;
  for (const auto& sec : truth.sections) zUm.push_back(sec.zUm);
  for (const auto& v : variants) {
    if (v.second.size() != masks.size())
      throw UsageError("evaluate", "variant " + v.first + " has " + std::to_string(v.second.size()) +
                                       " transforms for " + std::to_string(masks.size()) + " sections");
    ev.variants.push_back(score(masks, roiBox, ref, v, zUm, truth.mpp));
  }
  const auto centresOf = [&ev](const char* name) -> std::optional<std::vector<cv::Point2d>> {
    for (const VariantScore& s : ev.variants)
      if (s.variant == name) return s.lumenCentre;
    return std::nullopt;
  };
  const auto trueCentres = centresOf("truth"), localCentres = centresOf("truth-local");
  for (VariantScore& s : ev.variants) {
    if (trueCentres) lumenErrors(s.lumenCentre, *trueCentres, ref, s.lumenError, s.lumenErrorMedian, s.lumenErrorP95);
    if (localCentres)
      lumenErrors(s.lumenCentre, *localCentres, ref, s.lumenErrorLocal, s.lumenErrorLocalMedian, s.lumenErrorLocalP95);
  }
  return ev;
}

std::vector<Transform> localTrueTransforms(const GroundTruth& truth, const std::string& id, int ref) {
  const TruthVesselSection* r = truth.sections.at(size_t(ref)).vessel(id);
  if (!r || r->landmarks.empty()) return {};
  std::vector<Transform> out;
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    const TruthVesselSection* v = truth.sections[i].vessel(id);
    std::vector<Eigen::Vector2d> from, to;
    for (size_t k = 0; v && k < v->landmarks.size() && k < r->landmarks.size(); ++k)
      if (std::isfinite(v->landmarks[k].x) && std::isfinite(r->landmarks[k].x))
        from.emplace_back(v->landmarks[k].x, v->landmarks[k].y), to.emplace_back(r->landmarks[k].x, r->landmarks[k].y);
    if (from.size() < 3) {
      out.push_back(truth.trueToRef(int(i), ref));
      continue;
    }
    Eigen::Matrix2Xd a(2, Eigen::Index(from.size())), b(2, Eigen::Index(from.size()));
    for (size_t k = 0; k < from.size(); ++k) a.col(Eigen::Index(k)) = from[k], b.col(Eigen::Index(k)) = to[k];
    out.push_back(Eigen::umeyama(a, b, false));  // rotation and translation, no scale
  }
  return out;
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

int pairsWorseThanTruth(const std::vector<double>& pairs, const std::vector<double>& truthPairs, double marginPx) {
  int n = 0;
  for (size_t i = 0; i < pairs.size() && i < truthPairs.size(); ++i)
    n += std::isfinite(pairs[i]) && std::isfinite(truthPairs[i]) && pairs[i] > truthPairs[i] + marginPx;
  return n;
}

int pairsWorseThanTruth(const VariantScore& s, const VariantScore& truth, double marginPx) {
  return pairsWorseThanTruth(s.pairTre, truth.pairTre, marginPx);
}

}  // namespace wsi
