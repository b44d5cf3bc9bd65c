#include "core/vessel/VesselParams.h"

#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> VesselAnalysisParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "sectionThicknessUm", sectionThicknessUm, 1e-3, 1e4);
  check::range(out, "mppOverride", mppOverride, 0.0, 1e3);
  check::range(out, "maxVoxels", maxVoxels, 1000L, 2000000000L);
  check::range(out, "costPower", costPower, 0.0, 8.0);
  check::range(out, "smoothingRadii", smoothingRadii, 0.0, 10.0);
  check::range(out, "minSmoothingSections", minSmoothingSections, 0.0, 20.0);
  check::range(out, "pruneRadii", pruneRadii, 0.0, 20.0);
  check::range(out, "coverRadii", coverRadii, 1.0, 5.0);
  check::range(out, "minBranchRadiusRatio", minBranchRadiusRatio, 0.0, 1.0);
  check::range(out, "maxEndpoints", maxEndpoints, 2, 256);
  return out;
}

}  // namespace wsi
