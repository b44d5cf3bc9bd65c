// wsistack-cli map: level-0 points of one section into the reference frame (or back) through the
// merged field, one ROI's transform or the whole-tissue transform (core/field/MergedField.h).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/export/Export.h"
#include "core/field/PointsCsv.h"
#include "core/register/RegistrationIo.h"

namespace wsi::cli {
namespace {
namespace fs = std::filesystem;

struct MapOptions {
  std::string registration, points, out, roi;
  std::vector<std::string> leaveOut;
  int section = -1;
  SectionMapping field = SectionMapping::Merged;
  FieldParams fieldParams;
  bool inverse = false, force = false;
};

void run(const MapOptions& o) {
  const std::string tpath = (fs::path(o.registration) / "transforms.json").string();
  const StackTransforms t = readTransformsJson(tpath);
  const int n = int(t.files.size());
  if (o.section < 0 || o.section >= n)
    throw UsageError("--section", std::to_string(o.section) + " is not a section of " + tpath + " (0.." +
                                      std::to_string(n - 1) + ")");
  if (!o.out.empty() && fs::exists(o.out) && !o.force)
    throw UsageError(o.out, "output file exists (use --force to overwrite)");
  if (!o.out.empty() && fs::exists(o.out) && fs::equivalent(o.out, o.points))
    throw UsageError(o.out, "--out is the point list itself");
  const std::vector<Eigen::Vector2d> in = readPointsCsv(o.points);
  std::vector<Eigen::Vector2d> out;
  out.reserve(in.size());
  const size_t k = size_t(o.section);
  if (!o.roi.empty() || o.field == SectionMapping::WholeTissue) {
    const Transform m = o.roi.empty() ? t.wholeToRef[k] : t.finalToRef[size_t(roiIndex(t.rois, o.roi))][k];
    const Transform use = o.inverse ? Transform(m.inverse()) : m;
    for (const auto& p : in) out.push_back(apply(use, p));
  } else {
    for (const std::string& name : o.leaveOut) roiIndex(t.rois, name);  // a UsageError naming the ROIs
    const SectionField f = mergedField(t, o.section, referenceSize(t), o.fieldParams, o.leaveOut);
    for (const std::string& note : f.notes()) std::cerr << "wsistack-cli: warning: " << note << "\n";
    size_t stuck = 0;
    for (const auto& p : in) {
      bool ok = true;
      out.push_back(o.inverse ? f.toSection(p) : f.toReference(p, &ok));
      stuck += ok ? 0 : 1;
    }
    if (stuck)
      std::cerr << "wsistack-cli: warning: " << stuck << " point(s) could not be inverted through the field to "
                << "0.01 px (far outside the slide?); their nearest estimate is written\n";
  }
  const std::string csv = pointsToCsv(out);
  if (o.out.empty()) {
    std::fputs(csv.c_str(), stdout);
  } else {
    writeTextFile(o.out, csv);
  }
}

}  // namespace

void addFieldOptions(CLI::App* cmd, FieldParams& p) {
  cmd->add_option("--field-reach", p.reachPx,
                  "Merged field: level-0 px from a box at which its pull has halved (0: 0.1 x the reference "
                  "slide's diagonal)");
  cmd->add_option("--field-step", p.gridStepPx, "Merged field: grid spacing in level-0 px");
}

void addMapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "map", "Map level-0 points of a section into the reference frame (CSV 'x,y' in, 'x,y' out, same order)");
  auto o = std::make_shared<MapOptions>();
  cmd->add_option("--registration", o->registration, "Folder written by 'register --out' (transforms.json)")
      ->required();
  cmd->add_option("--section", o->section, "The section's index in transforms.json (0 = its first slice)")->required();
  cmd->add_option("--points", o->points, "CSV of level-0 points with the header line 'x,y'")->required();
  cmd->add_option("--out", o->out, "Write the mapped points here (default: standard output)");
  auto* roi = cmd->add_option("--roi", o->roi, "Map by this ROI's transform");
  addEnumOption(cmd, "--field", o->field, "merged (default) | whole-tissue")->excludes(roi);
  addFieldOptions(cmd, o->fieldParams);
  cmd->add_option("--leave-out", o->leaveOut, "Merged field: build it without these ROIs (repeatable)");
  cmd->add_flag("--inverse", o->inverse, "Map reference points into the section instead");
  cmd->add_flag("--force", o->force, "Overwrite --out");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
