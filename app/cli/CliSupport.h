#pragma once
// Small pieces shared by the CLI subcommands.
#include <string>
#include <vector>

#include "core/register/StackRegistrar.h"

namespace wsi::cli {

// The --roi values "x,y,w,h[,name]" -> RoiSpecs (core/common/RoiBoxText.h); an unnamed box at
// position k gets defaultRoiName(k, the names given). UsageError when one is malformed.
std::vector<RoiSpec> parseRois(const std::vector<std::string>& texts);
// The slices of `args`: one folder (natural-sorted slides in it) or a list of files.
std::vector<std::string> stackFiles(const std::vector<std::string>& args);
// Refuses an output folder that already has files unless `force`.
void prepareOutputDir(const std::string& dir, bool force);
// The registered mask folders (masks.json) `dir` names: itself, or its ROI subfolders (a 'lumen
// --out' folder), all of them sorted by name or those of `rois`. IoError when there is none or a
// named ROI has no masks.
std::vector<std::string> maskFolders(const std::string& dir, const std::vector<std::string>& rois);

}  // namespace wsi::cli
