#pragma once
// The facade: registers a stack of slices around one or more ROIs by chaining pairs outwards from
// a reference slice (stages: prepare → whole tissue → regional → optional fine).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/register/FineMI.h"
#include "core/register/RegionalSiftAligner.h"
#include "core/register/StackTransforms.h"
#include "core/register/TissueCheck.h"
#include "core/register/WholeTissue.h"

namespace wsi {

// Stack-level consistency (core/register/PoseGraph.h): each slice is also registered onto the one
// two before it in the chain, and every ROI's placements are solved jointly over all pairs.
struct StackParams {
  // Off by default: on the generated bench it lowers the drift from the reference (to-reference TRE
  // median 2.72 -> 1.90 px, 3 seeds) but raises the pair TRE (0.88 -> 1.02 px) and the time (1.3-1.4x);
  // docs/benchmark.md, "Stack-level consistency".
  bool skipPairs = false;
  int skipLevels = 1;           // the skip pair starts from the chain's placement: its finest level suffices
  double skipWeight = 1.0;      // a skip pair's weight against a consecutive pair's 1
  double robustScalePx = 2.0;   // a pair disagreeing by this much (level-0 px × 2^base level) counts half
  double flagResidualPx = 4.0;  // a pair left this far from the joint solution is flagged
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(StackParams, skipPairs, skipLevels, skipWeight, robustScalePx,
                                                flagResidualPx)

struct RegistrationParams {
  int reference = 0;            // index into the stack (active slices)
  bool regionalEnabled = true;  // false: whole-tissue only
  // A whole-tissue result whose confidence is below this flags the pair (its estimate is kept): the
  // rotation search found no clearly best angle, as with very different stains.
  double minWholeTissueConfidence = 0.05;
  WholeTissueParams wholeTissue;
  RegionalParams regional;
  FineParams fine;
  StackParams stack;              // used when regional is on
  TissueCheckParams tissueCheck;  // used when regional is on and fine is off
  std::vector<std::string> validate() const;
  // Valid settings that have no effect with the others ("stack.skipPairs: …"), for the user to read.
  std::vector<std::string> notes() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RegistrationParams, reference, regionalEnabled,
                                                minWholeTissueConfidence, wholeTissue, regional, fine, stack,
                                                tissueCheck)

// One ROI of one pair as the stack-level solution saw it.
struct StackCheck {
  int skipFixed = -1;                             // the slice `moving` was also registered onto; -1: none
  StageStatus skipStatus = StageStatus::Skipped;  // only an Ok skip pair is an edge
  Transform skipToRef = Transform::Identity();    // the skip pair's placement of `moving`
  double skipSeconds = 0;
  double residualPx = 0;      // RMS disagreement of this pair with the joint solution (level-0 px)
  double skipResidualPx = 0;  // the same for the skip pair
  // The skip pair's fine stage (with the fine stage on): Ok when skipToRef includes its result.
  StageStatus skipFineStatus = StageStatus::Skipped;
};

// One consecutive pair: `moving` registered onto the already registered `fixed`.
struct PairReport {
  int fixed = 0, moving = 0;
  WholeTissueResult whole;
  std::vector<RegionalResult> regional;  // per ROI (empty when regional is off)
  std::vector<FineResult> fine;          // per ROI (status Skipped when fine is off)
  std::vector<StackCheck> stack;         // per ROI (empty when the stack-level solution is off)
  std::vector<TissueCheck> tissue;       // per ROI (status Skipped when the check did not run)
  double prepareSeconds = 0;             // preparing the moving slice for whole-tissue work
  StageStatus status = StageStatus::Ok;  // worst of the stages; Failed when the slice was unreadable
  bool lowWholeConfidence = false;       // flagged: the whole-tissue search found no clearly best angle
  std::string message;
};

// A registration run: the stack's transforms and how each pair went.
struct StackRegistration : StackTransforms {
  std::vector<StageStatus> sliceStatus;  // Failed when the slice could not be read
  std::vector<PairReport> pairs;         // in processing order
  double seconds = 0;
};

// Throws UsageError for bad parameters, ROIs outside the reference slice or an empty stack, and
// IoError when the reference slice cannot be read. A later unreadable slice becomes a Failed pair.
StackRegistration registerStack(const std::vector<std::string>& files, const std::vector<RoiSpec>& rois,
                                const RegistrationParams& params, Progress& progress);

}  // namespace wsi
