#pragma once
// Where the centre line crosses the section planes, measured in the section itself: for a vessel
// that crosses the sections (not one running along them) the lumen's cut in a section is an
// ellipse whose centroid lies on the axis and whose area is the cross-section's divided by the
// cosine of the tilt. So each crossing gets the centroid and the area of its part of the section's
// lumen (the lumen pixels nearer to it than to any other branch's crossing in the same piece of
// lumen), and the radius is sqrt(area · |t_z| / π) with the tangent of the line through the centroids. Robust where the
// inscribed sphere is not: a few µm of section-to-section jitter, a lumen wider than the stack is deep. Internal.
#include <optional>
#include <vector>

#include "core/vessel/CentrelineGeometry.h"
#include "core/vessel/LumenVolume.h"

namespace wsi {

struct SectionCrossing {
  int plane = 0;                      // grid z index
  double along = 0;                   // arc length from the branch's start
  Eigen::Vector3d centroid{0, 0, 0};  // analysis units, z on the plane
  double area = 0;                    // of its part of the section's lumen (analysis units²)
};

// The area-equivalent radius of the cross-section perpendicular to a line with unit tangent `t`.
double crossingRadius(const SectionCrossing& c, const Eigen::Vector3d& t);

// Per crossing: where the line through its neighbours (up to three on each side, by z) puts its
// centroid when it lies farther from there than `tolerance` and four robust deviations (a section
// moved by an artefact), else nothing. Needs four crossings; drops none when a third would go.
std::vector<std::optional<Eigen::Vector3d>> crossingOutliers(const std::vector<SectionCrossing>& c, double tolerance);

// Crossings of every line (only where the line is steeper than `minTz` = |t_z|), in order along each.
std::vector<std::vector<SectionCrossing>> sectionCrossings(const std::vector<Polyline3>& lines, const LumenVolume& vol,
                                                           double minTz);

}  // namespace wsi
