#pragma once
// The true vessels behind a mask folder of a generated stack (wsistack-cli synth): the tube model
// rebuilt from the stack's synth_params.json (core/synth/TissueBlock.h), each tube's centre line
// and radius placed in the registered ROI frame by the reference section's block -> section
// transform (the true registration maps every section there), in the analysis's units. Section k
// of the masks is section k of the stack. Tubes are kept where they lie inside the ROI box; a
// branch's junction is a true branch point when it lies within the sectioned depth — else a note.
#include <string>

#include "core/lumen/RegisteredMasks.h"
#include "core/vessel/CentrelineScore.h"
#include "core/vessel/LumenVolume.h"

namespace wsi {

// IoError naming ground_truth.json or synth_params.json when missing or malformed; UsageError when
// `reference` is not a section of the stack or the stack has fewer sections than the masks.
TruthVesselModel vesselTruth(const std::string& stackDir, const RegisteredMasks& masks, const AnalysisUnits& units,
                             int reference);

}  // namespace wsi
