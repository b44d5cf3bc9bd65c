#pragma once
// Parameters of the vessel morphometry (core/vessel/VesselMorphometry.h). Plain struct, JSON round
// trip (missing keys keep their defaults), validate() lists every problem.
#include <string>
#include <vector>

#include "core/common/Json.h"

namespace wsi {

struct VesselAnalysisParams {
  double sectionThicknessUm = 4;       // distance between consecutive sections (paper: 4 µm)
  double mppOverride = 0;              // µm per level-0 px to use instead of the masks' (0 = the masks')
  long maxVoxels = 24000000;           // the lumen's bounding box is reduced in x/y until it fits
  double costPower = 2;                // minimal-path cost per step: length / distance-to-wall^power
  double smoothingRadii = 0.5;         // centre-line smoothing: Gaussian sigma in local radii…
  double minSmoothingSections = 1;     // …and at least this many section spacings
  double pruneRadii = 1.5;             // a side branch shorter than this × its parent's radius is a bulge
  double coverRadii = 1.3;             // lumen within this × the local radius of the centre line is explained
  double minBranchRadiusRatio = 0.35;  // unexplained lumen is a branch when its radius is this × the parent's
  int maxEndpoints = 16;               // openings plus blind ends followed at most
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(VesselAnalysisParams, sectionThicknessUm, mppOverride, maxVoxels,
                                                costPower, smoothingRadii, minSmoothingSections, pruneRadii, coverRadii,
                                                minBranchRadiusRatio, maxEndpoints)

}  // namespace wsi
