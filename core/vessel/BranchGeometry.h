#pragma once
// One branch of the centre line from its voxel path: a smooth line (resampled, Gaussian-smoothed,
// ends kept), moved onto the section crossings' centroids where the branch crosses the sections,
// with the radius along it (the crossings' area-equivalent radius, else the inscribed sphere's).
// Internal to core/vessel.
#include <vector>

#include "core/vessel/CentrelineGeometry.h"
#include "core/vessel/CentrelineTree.h"
#include "core/vessel/SectionCrossings.h"
#include "core/vessel/VesselMorphometry.h"

namespace wsi {

Polyline3 smoothLine(const Polyline3& raw, double typicalRadius, const VoxelGrid& g,
                     const VesselAnalysisParams& params);
// The voxel path of a tree segment, its ends at the nodes' positions (an opening's centroid).
Polyline3 rawLine(const VoxelTree& t, const TreeSegment& s, const VoxelGrid& g);
// The median distance to the wall along a segment's voxels.
double medianRadius(const TreeSegment& s, const std::vector<float>& dist);
// The branch (points, radii, length; id, parent and end kinds left to the caller).
VesselBranch branchFrom(const Polyline3& line, const std::vector<SectionCrossing>& cross, double typical,
                        const VoxelGrid& g, const std::vector<float>& dist, const VesselAnalysisParams& params);

}  // namespace wsi
