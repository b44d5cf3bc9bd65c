#include "core/metrics/Evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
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
  for (size_t i = 0; i < n; ++i) s.lumenCentre.push_back(centroidOf(warped[i], box, ds));
  s.tiltDeg = tiltOf(s.lumenCentre, zUm, mpp);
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
  std::vector<double> zUm;
  for (const auto& sec : truth.sections) zUm.push_back(sec.zUm);
  for (const auto& v : variants) {
    if (v.second.size() != masks.size())
      throw UsageError("evaluate", "variant " + v.first + " has " + std::to_string(v.second.size()) +
                                       " transforms for " + std::to_string(masks.size()) + " sections");
    ev.variants.push_back(score(masks, roiBox, ref, v, zUm, truth.mpp));
  }
  const auto truthScore =
      std::find_if(ev.variants.begin(), ev.variants.end(), [](const VariantScore& s) { return s.variant == "truth"; });
  if (truthScore == ev.variants.end()) return ev;
  const std::vector<cv::Point2d> trueCentres = truthScore->lumenCentre;
  for (VariantScore& s : ev.variants) {
    for (size_t i = 0; i < s.lumenCentre.size(); ++i)
      s.lumenError.push_back(cv::norm(s.lumenCentre[i] - trueCentres[i]));  // NaN where either has no lumen
    std::vector<double> others;
    for (size_t i = 0; i < s.lumenError.size(); ++i)
      if (int(i) != ref && std::isfinite(s.lumenError[i])) others.push_back(s.lumenError[i]);
    if (!others.empty()) s.lumenErrorMedian = median(others), s.lumenErrorP95 = percentile95(others);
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
