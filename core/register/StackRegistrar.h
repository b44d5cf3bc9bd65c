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
#include "core/register/WholeTissue.h"

namespace wsi {

struct RoiSpec {
  std::string name;
  cv::Rect box0;  // level-0 px of the reference slice
};

struct RegistrationParams {
  int reference = 0;            // index into the stack (active slices)
  bool regionalEnabled = true;  // false: whole-tissue only
  // A whole-tissue result whose confidence is below this flags the pair (its estimate is kept): the
  // rotation search found no clearly best angle, as with very different stains.
  double minWholeTissueConfidence = 0.05;
  WholeTissueParams wholeTissue;
  RegionalParams regional;
  FineParams fine;
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RegistrationParams, reference, regionalEnabled,
                                                minWholeTissueConfidence, wholeTissue, regional, fine)

// One consecutive pair: `moving` registered onto the already registered `fixed`.
struct PairReport {
  int fixed = 0, moving = 0;
  WholeTissueResult whole;
  std::vector<RegionalResult> regional;  // per ROI (empty when regional is off)
  std::vector<FineResult> fine;          // per ROI (status Skipped when fine is off)
  double prepareSeconds = 0;             // preparing the moving slice for whole-tissue work
  StageStatus status = StageStatus::Ok;  // worst of the stages; Failed when the slice was unreadable
  bool lowWholeConfidence = false;       // flagged: the whole-tissue search found no clearly best angle
  std::string message;
};

struct StackRegistration {
  int reference = 0;
  std::vector<std::string> files;
  std::vector<cv::Size> sizes0;                  // level-0 size per slice (0x0 if unreadable)
  std::vector<RoiSpec> rois;
  std::vector<Transform> wholeToRef;             // [slice] whole-tissue chain
  std::vector<std::vector<Transform>> regionalToRef;  // [roi][slice] after the regional stage
  std::vector<std::vector<Transform>> finalToRef;     // [roi][slice] after fine (= regional if off)
  std::vector<StageStatus> sliceStatus;          // Failed when the slice could not be read
  std::vector<PairReport> pairs;                 // in processing order
  double seconds = 0;
};

// Throws UsageError for bad parameters, ROIs outside the reference slice or an empty stack, and
// IoError when the reference slice cannot be read. A later unreadable slice becomes a Failed pair.
StackRegistration registerStack(const std::vector<std::string>& files, const std::vector<RoiSpec>& rois,
                                const RegistrationParams& params, Progress& progress);

}  // namespace wsi
