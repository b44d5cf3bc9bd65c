#include "core/vessel/CentrelineScore.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wsi {
namespace {

struct Nearest {
  int tube = -1;
  size_t point = 0;
  double distance = std::numeric_limits<double>::infinity();
};

Nearest nearestTruth(const TruthVesselModel& t, const Eigen::Vector3d& p) {
  Nearest n;
  for (size_t k = 0; k < t.tubes.size(); ++k)
    for (size_t i = 0; i < t.tubes[k].points.size(); ++i) {
      const double d = (t.tubes[k].points[i].position - p).norm();
      if (d < n.distance) n = {int(k), i, d};
    }
  return n;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  return v[k];
}

double arcLength(const TruthTube& t, size_t a, size_t b) {
  if (a > b) std::swap(a, b);
  double len = 0;
  for (size_t i = a + 1; i <= b; ++i) len += (t.points[i].position - t.points[i - 1].position).norm();
  return len;
}

// The trunk's two end points (the measured centre line's ends that are farthest apart along it).
std::pair<Eigen::Vector3d, Eigen::Vector3d> trunkEnds(const VesselAnalysis& a) {
  std::vector<Eigen::Vector3d> ends;
  for (int id : a.trunk) {
    const auto& b = a.branches[size_t(id - 1)];
    ends.push_back(b.points.front().position);
    ends.push_back(b.points.back().position);
  }
  std::pair<Eigen::Vector3d, Eigen::Vector3d> best{ends.front(), ends.back()};
  double far = -1;
  for (const auto& p : ends)
    for (const auto& q : ends)
      if ((p - q).norm() > far) far = (p - q).norm(), best = {p, q};
  return best;
}

void scoreLength(const VesselAnalysis& a, const TruthVesselModel& t, CentrelineScore& s) {
  if (a.trunk.empty() || t.tubes.empty()) return;
  const auto [p0, p1] = trunkEnds(a);
  // The true tube nearest the trunk as a whole (median distance of its points).
  double bestMedian = std::numeric_limits<double>::infinity();
  int tube = -1;
  for (size_t k = 0; k < t.tubes.size(); ++k) {
    TruthVesselModel one;
    one.tubes = {t.tubes[k]};
    std::vector<double> d;
    for (int id : a.trunk)
      for (const auto& p : a.branches[size_t(id - 1)].points) d.push_back(nearestTruth(one, p.position).distance);
    const double m = quantile(d, 0.5);
    if (m < bestMedian) bestMedian = m, tube = int(k);
  }
  TruthVesselModel one;
  one.tubes = {t.tubes[size_t(tube)]};
  const Nearest n0 = nearestTruth(one, p0), n1 = nearestTruth(one, p1);
  s.trunkTube = t.tubes[size_t(tube)].id;
  s.trunkLength = a.trunkLength;
  s.trueLength = arcLength(t.tubes[size_t(tube)], n0.point, n1.point);
  s.lengthError = s.trueLength > 0 ? (s.trunkLength - s.trueLength) / s.trueLength : NAN;
}

}  // namespace

CentrelineScore scoreCentreline(const VesselAnalysis& a, const TruthVesselModel& truth, double branchTolerance) {
  CentrelineScore s;
  std::vector<double> dist, radiusError;
  for (const auto& b : a.branches)
    for (const auto& p : b.points) {
      const Nearest n = nearestTruth(truth, p.position);
      if (n.tube < 0) continue;
      dist.push_back(n.distance);
      const double rt = truth.tubes[size_t(n.tube)].points[n.point].radius;
      if (rt > 0) radiusError.push_back(std::abs(p.radius - rt) / rt);
    }
  s.points = int(dist.size());
  s.medianDistance = quantile(dist, 0.5);
  s.p90Distance = quantile(dist, 0.9);
  s.medianRadiusError = quantile(radiusError, 0.5);
  scoreLength(a, truth, s);
  for (const auto& tb : truth.branchPoints) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& mb : a.branchPoints) best = std::min(best, (mb - tb).norm());
    s.branchPointDistances.push_back(best);
  }
  for (const auto& mb : a.branchPoints) {
    bool near = false;
    for (const auto& tb : truth.branchPoints) near = near || (mb - tb).norm() <= branchTolerance;
    s.spuriousBranchPoints += !near;
  }
  return s;
}

Json centrelineScoreToJson(const CentrelineScore& s, const TruthVesselModel& truth) {
  const auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  Json bp = Json::array();
  for (size_t k = 0; k < truth.branchPoints.size(); ++k) {
    const auto& p = truth.branchPoints[k];
    bp.push_back({{"true", {p.x(), p.y(), p.z()}}, {"distance", num(s.branchPointDistances[k])}});
  }
  return {{"points", s.points},
          {"median_distance", num(s.medianDistance)},
          {"p90_distance", num(s.p90Distance)},
          {"median_radius_error", num(s.medianRadiusError)},
          {"trunk_tube", s.trunkTube},
          {"trunk_length", num(s.trunkLength)},
          {"true_length", num(s.trueLength)},
          {"length_error", num(s.lengthError)},
          {"branch_points", bp},
          {"spurious_branch_points", s.spuriousBranchPoints},
          {"notes", truth.notes}};
}

}  // namespace wsi
