// wsistack-cli export: what users take away from a registration (see core/export/Export.h).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/export/Export.h"
#include "core/export/TruthMasks.h"
#include "core/lumen/MaskFolder.h"
#include "core/metrics/GroundTruth.h"

namespace wsi::cli {
namespace {

struct ExportOptions {
  std::string registration, out;
  std::vector<std::string> masks;
  ExportParams params;
  bool quiet = false;
};

// A folder written by `wsistack-cli lumen` (masks.json), or a generated stack (ground_truth.json)
// whose true lumen masks are warped by the registration.
void addMasks(ExportInput& in, const std::string& dir, const ExportParams& p) {
  namespace fs = std::filesystem;
  if (fs::exists(fs::path(dir) / "masks.json")) {
    in.masks.push_back(readMaskFolder(dir));
  } else if (fs::exists(fs::path(dir) / "ground_truth.json")) {
    const GroundTruth truth = readGroundTruth(dir);
    for (size_t r = 0; r < in.transforms.rois.size(); ++r)
      if (p.roi.empty() || in.transforms.rois[r].name == p.roi)
        in.masks.push_back(registeredTruthMasks(truth, in.transforms, int(r), p.downsample));
  } else {
    throw UsageError(dir, "--masks: neither masks.json (wsistack-cli lumen) nor ground_truth.json (synth) found");
  }
}

void run(const ExportOptions& o) {
  ExportInput in = exportInputFromFolder(o.registration);
  for (const auto& dir : o.masks) {
    addMasks(in, dir, o.params);
    in.inputs.push_back((std::filesystem::path(dir) / "masks.json").string());
  }
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  const ExportResult r = runExport(in, o.params, o.out, progress);
  for (const auto& w : r.warnings) std::cerr << "wsistack-cli: warning: " << w << "\n";
  for (const auto& f : r.files) std::printf("%s\n", f.c_str());
  std::printf("exported %zu file(s) in %.2f s\n", r.files.size(), r.seconds);
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Export registered stacks, transforms, masks or Dice for other tools");
  auto o = std::make_shared<ExportOptions>();
  ExportParams& p = o->params;
  cmd->add_option("--registration", o->registration, "Folder written by 'register --out' (transforms.json)")
      ->required();
  addEnumOption(cmd, "--what", p.kind,
                "roi-stack | whole-stack | transforms | elastix | masks | dice | geojson (QuPath: per slide, the "
                "ROI boxes and lumen outlines on the original slide) | field (the merged field per section: "
                "displacement image and elastix DeformationFieldTransform)")
      ->required();
  addEnumOption(cmd, "--field", p.field,
                "whole-stack: merged (one smooth field per section from every ROI) | whole-tissue (its matrix)");
  addFieldOptions(cmd, p.fieldParams);
  addEnumOption(cmd, "--format", p.format, "Stacks: tiff (ImageJ/Fiji) | ome-tiff");
  cmd->add_option("--downsample", p.downsample, "Level-0 px per output px (1 = level 0)");
  cmd->add_option("--roi", p.roi, "ROI name (default: the first; elastix/masks/dice: every ROI)");
  cmd->add_option("--thickness", p.sectionThicknessUm, "Section thickness in µm (z spacing of the stacks)");
  cmd->add_flag("--deflate", p.deflate, "Deflate-compressed TIFF pages");
  addEnumOption(cmd, "--elastix-unit", p.elastixUnit, "Physical unit of the elastix and field files: px | um | mm");
  cmd->add_option("--masks", o->masks,
                  "For masks/dice/geojson: a folder from 'wsistack-cli lumen' or a generated stack (repeatable)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("--force", p.force, "Write into a non-empty output folder");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
