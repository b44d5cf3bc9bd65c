#pragma once
// Exports of a registration for other tools: the registered ROI stack or the whole registered stack
// as ImageJ or OME TIFF, transforms.json, elastix TransformParameters, the registered lumen masks
// and their Dice. Stacks stream section by section (memory independent of the stack length); every
// file is written to "<name>.part" and renamed when complete; a cancel or an error leaves nothing.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/export/ExportParams.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/register/RegistrationIo.h"

namespace wsi {

struct ExportInput {
  StackTransforms transforms;          // files, reference, ROIs, wholeToRef, finalToRef
  Json transformsJson;                 // what "transforms" writes (the registration's transforms.json)
  std::vector<RegisteredMasks> masks;  // per ROI, for "masks" and "dice"
  std::vector<std::string> inputs;     // files an export must never write (slides, registration files)
};

// From a registration in memory (the GUI) and the parameters it ran with.
ExportInput exportInputFrom(const StackRegistration& reg, const RegistrationParams& params);
// From a folder written by `register --out` (reads DIR/transforms.json; IoError naming it).
ExportInput exportInputFromFolder(const std::string& registrationDir);

struct ExportResult {
  std::vector<std::string> files;     // final paths, in the order written
  std::vector<std::string> warnings;  // e.g. an unreadable section written white
  double seconds = 0;
};

// Runs the export `params.kind` into `outDir`. Throws UsageError (bad params, unknown ROI, a
// non-empty folder without params.force, no masks for masks/dice, a target that is an input),
// IoError naming the folder or file, Cancelled (then nothing of this export is left).
ExportResult runExport(const ExportInput& input, const ExportParams& params, const std::string& outDir,
                       Progress& progress);

// The index of ROI `name` (empty: 0); UsageError listing the ROIs when there is none such.
int roiIndex(const std::vector<RoiSpec>& rois, const std::string& name);

}  // namespace wsi
