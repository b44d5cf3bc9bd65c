#pragma once
// Parameters of the regional multi-resolution SIFT registration (paper, "Target blood vessel
// registration"). Also the reference example of the Params pattern (core/common/Json.h).
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/stain/StainSeparation.h"

namespace wsi {

// rigid: Kabsch, the design's choice | similarity: with scale, as the published code
enum class FitModel { Rigid, Similarity };
template <>
struct EnumNames<FitModel> {
  static constexpr std::pair<FitModel, std::string_view> names[] = {{FitModel::Rigid, "rigid"},
                                                                    {FitModel::Similarity, "similarity"}};
};

// How the proposals are scored over the pixels that are tissue in both ROIs: mi (mutual information:
// no relation between the two stains' intensities needed), ngf (normalised gradient fields),
// tissue-zssd (mean squared difference of the z-scored images, i.e. 2(1 − Pearson r)), or the paper's
// plain SSD over the whole ROI (ssd).
enum class RegionalCost { Mi, Ngf, TissueZssd, Ssd };
template <>
struct EnumNames<RegionalCost> {
  static constexpr std::pair<RegionalCost, std::string_view> names[] = {{RegionalCost::Mi, "mi"},
                                                                        {RegionalCost::Ngf, "ngf"},
                                                                        {RegionalCost::TissueZssd, "tissue-zssd"},
                                                                        {RegionalCost::Ssd, "ssd"}};
};

struct RegionalParams {
  int levels = 4;  // r = levels-1 … 0; ROI^r has ROI^0's pixel size, centred at c/2^r
  // The levels above the finest one (the base level b, see maxRoiSide) only bring the estimate
  // within reach of the next: they analyse ROI^r at this fraction of ROI^0's pixel size (1 = the
  // paper's scheme; 0.5 = a quarter of the pixels, SIFT and reads for those levels). Never below
  // 384 px per side: smaller boxes keep their full size at every level.
  double coarseLevelScale = 0.5;
  int siftOctaveLayers = 10;  // paper: 10 layers per octave
  double siftContrastThreshold = 0.02;
  double siftEdgeThreshold = 10.0;
  double siftSigma = 1.6;
  int maxKeypoints = 1000;  // strongest keypoints kept per ROI (0 = all)
  // OpenCV's SIFT always doubles its input first (octave -1). false: SIFT sees the ROI at half
  // size, so its first octave works at the ROI's own resolution — a quarter of the cost and memory.
  bool siftUpsample = false;
  // ROI boxes larger than this many px per side start at a coarser base level b (the smallest with
  // side / 2^b <= maxRoiSide) and run levels b+levels-1 … b: the whole box is always matched, cost
  // and memory stay bounded whatever box the user draws, precision stays a fraction of the box.
  int maxRoiSide = 1024;
  // A box smaller than this many level-0 px per side is registered on a box of this side around its
  // centre (clipped to the reference slice): a small vessel's box holds too little tissue for SIFT
  // and the cost at its finest level. The result applies to the user's box; report.json says so
  // (`context_box`). 0 = the box as drawn.
  int minContextPx = 256;
  // Spatial coordinates appended to the 128-d descriptor: ROI-local (x, y) in px of the current
  // level times this weight. OpenCV descriptors have L2 norm ≈ 512 and true matches are typically
  // 100-250 apart, so a weight of 4 makes a 25 px disagreement with the incoming estimate cost about
  // as much as a poor descriptor; the published code used weight 2^k on raw coordinates.
  double spatialWeight = 4.0;
  double ratioTest = 0.8;  // Lowe's ratio on the extended descriptors
  int maxMatches = 8;      // best matches kept; C(8,3) = 56 rigid proposals
  FitModel fit = FitModel::Rigid;
  // The image the features and the cost see: "hematoxylin" (colour deconvolution: what every H&E
  // and IHC section shares), "optical-density" or "luminance" (the paper's).
  StainChannel channel = StainChannel::Hematoxylin;
  RegionalCost cost = RegionalCost::Mi;  // proposal selection
  int costMaxSide = 384;                 // proposals are scored on the ROI resampled to at most this side
  int costSamples = 30000;               // mi: a regular grid of at most this many tissue px is scored (0 = all)
  double tissueThreshold = 215.0;        // tissue-zssd, ssd: grey below this is tissue (white lumen/background above)
  double tissueMinOd = 0.05;             // mi, ngf: mean optical density above this is tissue
  double distancePenalty = 0.002;        // cost added per px (at the level) that a proposal moves the ROI centre
  double maxJumpFraction = 0.25;      // a level estimate moving the ROI centre more than this × ROI size is rejected
  double maxPairShiftFraction = 0.5;  // the whole pair's result may move the ROI centre at most this × ROI side
  int minMatches = 3;
  // After selection, refit the chosen proposal by least squares on all matches it explains within
  // inlierTolerancePx (px at the level). false = the paper's plain triple selection.
  bool refineInliers = true;
  double inlierTolerancePx = 2.0;
  // The fixed slice's level images (grey + SIFT) are the ones made when it was the moving slice of
  // the previous pair, provided its final placement differs from the one they were rendered with by
  // at most reuseMaxShiftFraction × the ROI side at the ROI centre and 2° — half the SIFT and reads.
  bool reuseFixedImages = true;
  double reuseMaxShiftFraction = 0.02;
  // After the finest level, the box is cut into 3×3 overlapping blocks, each matched between the
  // fixed image and the registered moving one by its fine texture (core/register/LocalMisfit.h).
  // Level-0 px: the blocks still this far apart (median) flag the pair `misaligned`; two blocks
  // this far apart flag it `deformed` (a fold, compression or tear inside the box: no rigid
  // transform aligns all of it). Either keeps the estimate. Blocks whose correlation peak is below
  // misfitMinResponse are not trusted. Defaults: see docs/benchmark.md for how they were measured.
  double flagMisfitPx = 4.0;
  double flagDeformationPx = 8.0;
  double misfitMinResponse = 0.3;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RegionalParams, levels, coarseLevelScale, siftOctaveLayers,
                                                siftContrastThreshold, siftEdgeThreshold, siftSigma, maxKeypoints,
                                                siftUpsample, maxRoiSide, minContextPx, spatialWeight, ratioTest,
                                                maxMatches, fit, channel, cost, costMaxSide, costSamples,
                                                tissueThreshold, tissueMinOd, distancePenalty, maxJumpFraction,
                                                maxPairShiftFraction, minMatches, refineInliers, inlierTolerancePx,
                                                reuseFixedImages, reuseMaxShiftFraction, flagMisfitPx,
                                                flagDeformationPx, misfitMinResponse)

}  // namespace wsi
