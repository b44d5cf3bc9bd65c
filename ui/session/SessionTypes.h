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

// Which parts of `now` differ from `was`: "slices", "reference", "rois", "params" (empty: none).
std::vector<std::string> inputDifferences(const RunInputs& was, const RunInputs& now);

// Where a set of lumen masks came from.
// Drawn: painted by hand in the alignment check on a section that had no mask.
enum class MaskOrigin { Segmented, Imported, Drawn };
std::string toString(MaskOrigin origin);                // "segmented" | "imported" | "drawn"
MaskOrigin maskOriginFromString(const std::string& s);  // UsageError on anything else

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
