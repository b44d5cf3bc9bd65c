#pragma once
// The project file (JSON) that the GUI and the CLI both read: the stack (files in order, excluded
// flags), the reference slice, the ROIs with their colours, the registration parameters and the
// last registration result (the content of transforms.json and report.json, embedded).
//
//   { "format": "wsistack-project", "format_version": 2,   // version 1 (no "lumen") is read too
//     "slices": [ {"file": "...", "excluded": false}, ... ],
//     "reference": 0,                     // index into "slices" (all of them, excluded included)
//     "rois": [ {"name": "v1", "box": [x, y, w, h], "colour": "#rrggbb"}, ... ],
//     "params": { RegistrationParams },   // params.reference is derived from "reference" on load
//     "result": { "transforms": {...}, "report": {...},     // optional
//                 "dice": [[d01, d12, ...], ...],          // generator truth: [roi][k] = Dice(slice k, k+1); null =
//                 unknown "lumen": [ ProjectLumen, ... ] }         // the result's lumen masks (ProjectLumen.h),
//                 optional
//   }
// Relative slice paths are resolved against the project file's folder on load.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/project/ProjectLumen.h"
#include "core/register/RegistrationIo.h"
#include "core/register/StackRegistrar.h"

namespace wsi {

struct ProjectSlice {
  std::string file;
  bool excluded = false;
};

struct ProjectRoi {
  std::string name;
  cv::Rect box0;                   // level-0 px of the reference slice
  std::string colour = "#ff0000";  // "#rrggbb"
};

struct ProjectResult {
  Json transforms;                                        // exactly what transformsToJson wrote
  Json report;                                            // exactly what reportToJson wrote (may be null)
  std::shared_ptr<const StackRegistration> registration;  // both parsed back (see ResultJson.h)
  RegistrationParams params;  // what the result was computed with (transforms.params; reference = its index)
  // The generator truth's Dice: [roi][k] = Dice(slice k, slice k+1); NaN unknown; may be empty.
  std::vector<std::vector<double>> dicePerRoi;
  std::vector<ProjectLumen> lumen;  // the result's lumen masks (segmented, imported, drawn; edited or not)
};

struct Project {
  static constexpr int kFormatVersion = 2;  // 2 added result.lumen

  std::vector<ProjectSlice> slices;
  int reference = 0;  // index into `slices`; must not be excluded
  std::vector<ProjectRoi> rois;
  RegistrationParams params;
  std::optional<ProjectResult> result;

  // Files of the slices not excluded, in order.
  std::vector<std::string> activeFiles() const;
  // What registerStack needs: params with `reference` mapped to the active index.
  RegistrationParams registrationParams() const;
  std::vector<RoiSpec> roiSpecs() const;
  // Stores the result of a registration run (transforms.json + report.json content, Dice if known),
  // with the parameters it ran with (default: registrationParams(), i.e. the project's).
  void setResult(const StackRegistration& reg, const std::vector<std::vector<double>>& dicePerRoi = {},
                 const std::optional<RegistrationParams>& ranWith = std::nullopt);

  // Human-readable problems ("rois[1].colour: must be \"#rrggbb\", got \"red\""); empty = valid.
  std::vector<std::string> validate() const;
};

Json projectToJson(const Project& p);
// `subject` names the source in errors (normally the file). `baseDir` resolves relative paths
// (empty: keep them as they are). Throws IoError(subject, "<field>: <problem>").
Project projectFromJson(const Json& j, const std::string& subject, const std::string& baseDir = {});

// Atomic (".part" then rename). Throws UsageError(path, …) for an invalid project, IoError on write.
void saveProject(const std::string& path, const Project& p);
// Throws IoError naming the file and the field for a missing, truncated or malformed file, NaN/inf,
// wrong types, unknown keys and an unknown format_version.
Project loadProject(const std::string& path);

// "#rrggbb" with hexadecimal digits.
bool isColourHex(const std::string& s);

}  // namespace wsi
