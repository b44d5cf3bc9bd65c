#pragma once
// A measured centre line against a true one (a generated stack's tube model, a phantom): the
// distance of every measured point to the true centre line, the radius error, the trunk length
// against the true length between the same ends, and how near every true branch point a measured
// one lies. Used by `wsistack-cli analyse --truth`, the tests and bench/vessel_analysis.sh.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/Json.h"
#include "core/vessel/VesselMorphometry.h"

namespace wsi {

struct TruthTube {
  std::string id;
  std::vector<CentrelinePoint> points;  // densely sampled (≤ 0.5 analysis units apart), analysis units
};

struct TruthVesselModel {
  std::vector<TruthTube> tubes;
  std::vector<Eigen::Vector3d> branchPoints;  // inside the analysed volume
  std::vector<std::string> notes;             // e.g. branch points outside the sectioned depth
};

struct CentrelineScore {
  int points = 0;
  double medianDistance = NAN, p90Distance = NAN;                 // measured point -> true centre line
  double medianRadiusError = NAN;                                 // |r − r_true| / r_true, median over the points
  double trunkLength = NAN, trueLength = NAN, lengthError = NAN;  // lengthError relative, signed
  std::string trunkTube;                                          // the true tube the trunk follows
  std::vector<double> branchPointDistances;  // per true branch point: to the nearest measured one (inf: none)
  int spuriousBranchPoints = 0;              // measured ones farther than `branchTolerance` from every true one
};

CentrelineScore scoreCentreline(const VesselAnalysis& a, const TruthVesselModel& truth, double branchTolerance);
Json centrelineScoreToJson(const CentrelineScore& s, const TruthVesselModel& truth);

}  // namespace wsi
