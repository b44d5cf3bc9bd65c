#pragma once
// Scores registered transforms against the generator's ground truth: Dice of consecutive
// registered lumen masks inside the ROI and the ROI-centre target registration error (TRE), and the
// vessel's geometry: where its registered lumen centres lie against the true rigid transforms', and
// its tilt through the stack.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/metrics/Dice.h"
#include "core/metrics/GroundTruth.h"

namespace wsi {

struct VariantScore {
  std::string variant;           // "none", "whole-tissue", "regional", "fine", "truth", …
  std::vector<double> pairDice;  // [i] = Dice(section i, section i+1); NaN if both masks empty
  std::vector<double> tre;       // [i] = ROI-centre TRE of section i against the reference, level-0 px
  std::vector<double> pairTre;   // [i] = ROI-centre TRE of section i+1 against section i (no chain drift)
  // The same at the tissue around the ROI: per pair the median, over the generator's tissue landmarks
  // (a ring about the ROI centre, off every lumen), of the distance between a landmark's two
  // registered positions. The ROI centre lies in the lumen, where nothing in the image shows the
  // tissue's motion; the landmarks also see a rotation error. NaN without landmarks (older stacks).
  std::vector<double> tissueTre;      // [i] = section i against the reference
  std::vector<double> tissuePairTre;  // [i] = section i+1 against section i
  MeanStd dice;
  double treMedian = 0, treMax = 0;
  double pairTreMedian = 0, pairTreMax = 0;
  double tissueTreMedian = std::numeric_limits<double>::quiet_NaN();
  double tissuePairTreMedian = std::numeric_limits<double>::quiet_NaN();
  // Geometry. lumenCentre[i]: centroid of section i's registered lumen mask, reference-frame
  // level-0 px (NaN when the section has no lumen). lumenError[i]: its distance to the lumen centre
  // under the true rigid transforms (the "truth" variant; empty without one) — the centreline error.
  std::vector<cv::Point2d> lumenCentre;
  std::vector<double> lumenError;
  double lumenErrorMedian = std::numeric_limits<double>::quiet_NaN();
  double lumenErrorP95 = std::numeric_limits<double>::quiet_NaN();
  // The same against the "truth-local" variant (the tissue landmarks' own rigid motion, warps
  // included; empty without one): where an ideal rigid registration of the tissue around the ROI
  // puts the lumen.
  std::vector<double> lumenErrorLocal;
  double lumenErrorLocalMedian = std::numeric_limits<double>::quiet_NaN();
  double lumenErrorLocalP95 = std::numeric_limits<double>::quiet_NaN();
  // The angle between the vessel and the section normal, from a least-squares line through the
  // lumen centres against the sections' depth (degrees; NaN without µm/px, depths or 3 lumens).
  double tiltDeg = std::numeric_limits<double>::quiet_NaN();
};

struct VesselEvaluation {
  std::string roi;
  std::string vessel;
  std::vector<VariantScore> variants;
};

// The pairs of `s` whose pair TRE exceeds the true rigid transforms' (`truth`) by more than
// `marginPx`. The generator deforms tissue within a section (folds, compression, warps), so a large
// pair TRE is often the same for the truth: no rigid transform follows the tissue there. These are
// the pairs a registration got wrong.
int pairsWorseThanTruth(const VariantScore& s, const VariantScore& truth, double marginPx);
// The same on any per-pair error (e.g. tissuePairTre).
int pairsWorseThanTruth(const std::vector<double>& pairs, const std::vector<double>& truthPairs, double marginPx);

using NamedTransforms = std::pair<std::string, std::vector<Transform>>;  // per slice, into the ref frame

// Per section, the rigid transform that best maps its tissue landmarks of vessel `id` onto the
// reference section's (least squares, Eigen::umeyama): the motion of the tissue around that ROI with
// the sections' warps, folds and compressions, of which the true rigid transforms (trueToRef) hold
// only the rigid part. A section with fewer than 3 landmarks known in both gets trueToRef. Empty when
// the ground truth has no landmarks (stacks generated before them).
std::vector<Transform> localTrueTransforms(const GroundTruth& truth, const std::string& id, int ref);

// `roiBox` is the ROI in level-0 px of section `ref`. Masks are read from the truth folder. With a
// variant named "truth", every variant's lumenError is measured against it; with one named
// "truth-local", lumenErrorLocal against that.
VesselEvaluation evaluateVessel(const GroundTruth& truth, const std::string& vesselId, const cv::Rect& roiBox, int ref,
                                const std::vector<NamedTransforms>& variants);

// The vessel whose truth ROI centre (in section `ref`) is nearest to the box centre, or the one
// named `name` if there is such a vessel id.
std::string matchVessel(const GroundTruth& truth, const std::string& name, const cv::Rect& box, int ref);

}  // namespace wsi
