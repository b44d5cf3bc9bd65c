#include "core/register/RegionalParams.h"

#include "core/common/Validate.h"

namespace wsi {

std::vector<std::string> RegionalParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "levels", levels, 1, 8);
  check::range(out, "coarseLevelScale", coarseLevelScale, 0.125, 1.0);
  check::range(out, "siftOctaveLayers", siftOctaveLayers, 1, 20);
  check::range(out, "siftContrastThreshold", siftContrastThreshold, 0.0, 1.0);
  check::range(out, "siftEdgeThreshold", siftEdgeThreshold, 1.0, 100.0);
  check::range(out, "siftSigma", siftSigma, 0.1, 10.0);
  check::range(out, "maxKeypoints", maxKeypoints, 0, 100000);
  check::range(out, "maxRoiSide", maxRoiSide, 64, 8192);
  check::range(out, "minContextPx", minContextPx, 0, 8192);
  check::range(out, "spatialWeight", spatialWeight, 0.0, 1000.0);
  check::range(out, "ratioTest", ratioTest, 0.1, 1.0);
  check::range(out, "maxMatches", maxMatches, 3, 20);
  check::range(out, "tissueMinOd", tissueMinOd, 0.0, 2.0);
  check::range(out, "costMaxSide", costMaxSide, 32, 8192);
  if (costSamples != 0) check::range(out, "costSamples", costSamples, 1000, 100000000);
  check::range(out, "tissueThreshold", tissueThreshold, 1.0, 255.0);
  check::range(out, "distancePenalty", distancePenalty, 0.0, 10.0);
  check::range(out, "maxJumpFraction", maxJumpFraction, 0.0, 10.0);
  check::range(out, "maxPairShiftFraction", maxPairShiftFraction, 0.0, 100.0);
  check::range(out, "minMatches", minMatches, 3, 20);
  check::range(out, "inlierTolerancePx", inlierTolerancePx, 0.1, 100.0);
  check::range(out, "reuseMaxShiftFraction", reuseMaxShiftFraction, 0.0, 1.0);
  check::range(out, "flagMisfitPx", flagMisfitPx, 0.1, 1000.0);
  check::range(out, "flagDeformationPx", flagDeformationPx, 0.1, 1000.0);
  check::range(out, "misfitMinResponse", misfitMinResponse, 0.01, 0.99);
  return out;
}

}  // namespace wsi
