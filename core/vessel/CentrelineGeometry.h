#pragma once
// Polyline helpers of the centre line: resampling by arc length and Gaussian smoothing that keeps
// both end points (odd reflection about each end, so a straight line stays straight). Internal.
#include <vector>

#include <Eigen/Core>

namespace wsi {

using Polyline3 = std::vector<Eigen::Vector3d>;

double polylineLength(const Polyline3& p);
// Points every `step` (at least two: the ends) along `p`.
Polyline3 resampleByLength(const Polyline3& p, double step);
// `p` sampled every `step`; Gaussian of `sigma` (same unit), ends fixed.
Polyline3 smoothKeepingEnds(const Polyline3& p, double step, double sigma);

}  // namespace wsi
