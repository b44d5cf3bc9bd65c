#pragma once
// The plain values the session (ui/session/Session.h) holds besides the stack and the ROIs: what a
// registration was computed from, the lumen masks with where they came from, and the Dice series
// derived from them. No Qt objects here, so that core-facing code (project files) can use them.
#include <memory>
#include <string>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

// What a registration runs on: the included slices in order, the ROIs, the reference among the
// included slices and the parameters (params.reference is `reference`).
struct RunInputs {
  std::vector<std::string> files;
  std::vector<RoiSpec> rois;
  int reference = 0;  // index into `files`
  RegistrationParams params;
};

// What changed in the inputs since a result was computed (the order or selection of the slices, the
// reference slice, the ROIs, the parameters).
enum class StaleReason { Slices, Reference, Rois, Params };

// Which parts of `now` differ from `was`, in that order (empty: none).
std::vector<StaleReason> inputDifferences(const RunInputs& was, const RunInputs& now);

// Where a set of lumen masks came from (its name in project files: see EnumNames below).
// Drawn: painted by hand in the alignment check on a section that had no mask.
enum class MaskOrigin { Segmented, Imported, Drawn };

// The lumen masks of one ROI of the session's result.
struct LumenEntry {
  RegisteredMasks masks;
  MaskOrigin origin = MaskOrigin::Segmented;
  bool edited = false;             // painted or erased in the alignment check since
  std::vector<std::string> notes;  // per section, what the segmentation or the import said (may be empty)
};

// Where a Dice series comes from: the masks of the session, or the generator's true masks of a
// synthetic stack (computed with the registration).
enum class DiceSource { Segmented, Imported, Drawn, Truth };

struct DiceSeries {
  std::string roi;
  DiceSource source = DiceSource::Segmented;
  bool edited = false;
  std::vector<double> values;  // [k] = Dice(section k, k+1); NaN unknown
  std::vector<int> drops;      // pairs k whose Dice is well below the series' median (diceDrops)
};

}  // namespace wsi::ui

template <>
struct wsi::EnumNames<wsi::ui::MaskOrigin> {
  static constexpr std::pair<ui::MaskOrigin, std::string_view> names[] = {{ui::MaskOrigin::Segmented, "segmented"},
                                                                          {ui::MaskOrigin::Imported, "imported"},
                                                                          {ui::MaskOrigin::Drawn, "drawn"}};
};
