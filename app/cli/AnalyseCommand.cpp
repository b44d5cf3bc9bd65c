// wsistack-cli analyse: vessel morphometry of registered lumen masks (centre line, radius, length,
// tortuosity, branches, volume, surface) -> FILE.json + FILE.csv + FILE-centreline.csv.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/export/TruthMasks.h"
#include "core/lumen/MaskFolder.h"
#include "core/lumen/RoiFrame.h"
#include "core/mesh/VesselCentreline.h"
#include "core/metrics/GroundTruth.h"
#include "core/vessel/CentrelineScore.h"
#include "core/vessel/VesselAnalysisIo.h"
#include "core/vessel/VesselTruth.h"

namespace wsi::cli {
namespace {
namespace fs = std::filesystem;

struct AnalyseOptions {
  std::string masks, registration, out, paramsFile, truth, saveMasks;
  std::vector<std::string> rois;
  std::optional<double> thickness, mpp;
  double downsample = 0;
  int reference = -1;
  bool vtp = false, noSurface = false, force = false, quiet = false;
};

VesselAnalysisParams collectParams(const AnalyseOptions& o) {
  VesselAnalysisParams p;
  if (!o.paramsFile.empty()) p = paramsFromJson<VesselAnalysisParams>(readJsonFile(o.paramsFile), o.paramsFile);
  if (o.thickness) p.sectionThicknessUm = *o.thickness;
  if (o.mpp) p.mppOverride = *o.mpp;
  check::throwIfInvalid(p.validate(), o.paramsFile.empty() ? "analysis parameters" : o.paramsFile);
  return p;
}

void checkOutput(const AnalyseOptions& o) {
  if (fs::path(o.out).extension() != ".json") throw UsageError(o.out, "--out must name a .json file");
  std::error_code ec;
  if (fs::exists(o.out, ec) && !o.force) throw UsageError(o.out, "output file exists (use --force to overwrite)");
  const fs::path parent = fs::path(o.out).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
}

void printSummary(const VesselAnalysis& a) {
  const char* u = a.units.micrometres ? "um" : "px";
  if (a.status != StageStatus::Ok) {
    std::printf("ROI %s: %s\n", a.roiName.c_str(), a.message.c_str());
    return;
  }
  std::printf(
      "ROI %s: length %s %s (trunk %s, tortuosity %s), mean radius %s %s (%s .. %s), %zu branch point(s), "
      "%zu branch(es), volume %s %s^3, surface %s %s^2\n",
      a.roiName.c_str(), readableNumber(a.length).c_str(), u, readableNumber(a.trunkLength).c_str(),
      readableNumber(a.tortuosity).c_str(), readableNumber(a.meanRadius).c_str(), u,
      readableNumber(a.minRadius).c_str(), readableNumber(a.maxRadius).c_str(), a.branchPoints.size(),
      a.branches.size(), readableNumber(a.volume).c_str(), u,
      std::isfinite(a.surface) ? readableNumber(a.surface).c_str() : "-", u);
  for (const auto& n : a.notes) std::printf("  note: %s\n", n.c_str());
}

void printScore(const std::string& roi, const CentrelineScore& s, const TruthVesselModel& t) {
  std::printf(
      "ROI %s vs truth: centre line median %.2f (p90 %.2f), radius error %.1f %%, trunk %.1f vs %.1f (%+.1f %%, %s)",
      roi.c_str(), s.medianDistance, s.p90Distance, 100 * s.medianRadiusError, s.trunkLength, s.trueLength,
      100 * s.lengthError, s.trunkTube.c_str());
  for (double d : s.branchPointDistances) std::printf(", branch point within %.1f", d);
  std::printf(", %d spurious branch point(s)\n", s.spuriousBranchPoints);
  for (const auto& n : t.notes) std::printf("  truth: %s\n", n.c_str());
}

struct LoadedMasks {
  std::vector<RegisteredMasks> masks;
  std::vector<std::string> sources;
  std::vector<std::vector<std::pair<int, std::string>>> flagged;  // per mask set: the lumen step's flagged sections
  int reference = 0;
};

// Mask folders, or a generated stack's true masks warped by --registration (as `export` takes them).
LoadedMasks loadMasks(const AnalyseOptions& o) {
  LoadedMasks out;
  out.reference = std::max(o.reference, 0);
  const fs::path dir(o.masks);
  if (!fs::exists(dir / "masks.json") && fs::exists(dir / "ground_truth.json")) {
    if (o.registration.empty())
      throw UsageError("--masks " + o.masks, "a generated stack's true masks need --registration (transforms.json)");
    const StackTransforms t = readTransformsJson((fs::path(o.registration) / "transforms.json").string());
    const GroundTruth truth = readGroundTruth(o.masks);
    std::vector<int> rois;
    for (const auto& name : o.rois) rois.push_back(findRoi(t.rois, name));
    if (o.rois.empty())
      for (int r = 0; r < int(t.rois.size()); ++r) rois.push_back(r);
    for (int r : rois) {
      const double ds = roiFrame(t, r, o.downsample).downsample;
      out.masks.push_back(registeredTruthMasks(truth, t, r, ds));
      out.sources.push_back(o.masks + " (true masks of " + t.rois[size_t(r)].name + ")");
    }
    if (o.reference < 0) out.reference = t.reference;
    return out;
  }
  if (!o.registration.empty()) throw UsageError("--registration", "only with --masks naming a generated stack");
  for (const auto& d : maskFolders(o.masks, o.rois)) {
    out.masks.push_back(readMaskFolder(d));
    out.sources.push_back(d);
    out.flagged.push_back(flaggedMaskSections(d));
  }
  return out;
}

void run(const AnalyseOptions& o) {
  const VesselAnalysisParams params = collectParams(o);
  checkOutput(o);
  const LoadedMasks loaded = loadMasks(o);
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  std::vector<VesselAnalysis> results;
  Json truthJson = Json::array();
  for (size_t m = 0; m < loaded.masks.size(); ++m) {
    const RegisteredMasks& masks = loaded.masks[m];
    if (!o.saveMasks.empty()) writeMaskFolder((fs::path(o.saveMasks) / masks.roiName).string(), masks);
    VesselAnalysis a = analyseVessel(masks, params, progress);
    if (m < loaded.flagged.size() && !loaded.flagged[m].empty()) {
      // The masks are analysed as they are; the figures may follow a leak, and the user must know.
      std::string list;
      for (const auto& [section, flag] : loaded.flagged[m])
        list += (list.empty() ? "" : ", ") + std::to_string(section);
      const std::string note = "the lumen step flagged section(s) " + list + " (" + loaded.flagged[m].front().second +
                               "): the figures include their masks; check or correct them";
      a.notes.push_back(note);  // printed with the summary, and in the JSON
    }
    if (a.status == StageStatus::Ok && !o.noSurface) measureSurface(a, masks, progress);
    printSummary(a);
    if (!o.truth.empty() && a.status == StageStatus::Ok) {
      const TruthVesselModel truth = vesselTruth(o.truth, masks, a.units, loaded.reference);
      const CentrelineScore s = scoreCentreline(a, truth, 20.0);  // 20 µm: the target of issue 13
      printScore(a.roiName, s, truth);
      Json j = centrelineScoreToJson(s, truth);
      j["roi"] = a.roiName;
      truthJson.push_back(j);
    }
    results.push_back(std::move(a));
  }
  Json extra = {{"masks", loaded.sources}};
  if (!o.truth.empty())
    extra["truth"] = {{"stack", pathToJson(o.truth)}, {"reference", loaded.reference}, {"rois", truthJson}};
  for (const auto& path : writeVesselAnalyses(o.out, results, params, extra)) std::printf("wrote %s\n", path.c_str());
  if (o.vtp) {
    const std::string stem = o.out.substr(0, o.out.size() - 5);
    for (const auto& a : results) {
      if (a.status != StageStatus::Ok) continue;
      const std::string path = stem + "-" + a.roiName + ".vtp";
      writeCentrelineVtp(a, path);
      std::printf("wrote %s\n", path.c_str());
    }
  }
  bool anyOk = false;
  for (const auto& a : results) anyOk = anyOk || a.status == StageStatus::Ok;
  if (!anyOk) exitCode() = kError;
}

}  // namespace

void addAnalyseCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyse",
                                 "Vessel morphometry of registered lumen masks: centre line, radius, "
                                 "length, tortuosity, branches, volume, surface");
  cmd->alias("analyze");
  auto o = std::make_shared<AnalyseOptions>();
  cmd->add_option("--masks", o->masks,
                  "Mask folder (masks.json), a 'lumen --out' folder, or a generated stack (its true masks, with "
                  "--registration)")
      ->required();
  cmd->add_option("--registration", o->registration, "With a generated stack as --masks: the registration folder");
  cmd->add_option("--downsample", o->downsample,
                  "With --registration: level-0 px per mask px (default: ROI side <= 512)");
  cmd->add_option("--save-masks", o->saveMasks,
                  "Also write the masks analysed as mask folders DIR/<roi> (e.g. for 'mesh')");
  cmd->add_option("--roi", o->rois, "ROI subfolder to analyse (repeatable; default: all)");
  cmd->add_option("--out", o->out, "Result FILE.json (FILE.csv and FILE-centreline.csv are written beside it)")
      ->required();
  cmd->add_option("--thickness", o->thickness, "Section thickness in um (default 4)");
  cmd->add_option("--mpp", o->mpp, "um per level-0 px, instead of the masks' (when the slides do not say)");
  cmd->add_option("--params", o->paramsFile, "Analysis parameters (JSON, VesselAnalysisParams keys)");
  cmd->add_flag("--vtp", o->vtp, "Also write each ROI's centre line as FILE-<roi>.vtp");
  cmd->add_flag("--no-surface", o->noSurface, "Skip the surface area (it needs the 3D mesh)");
  cmd->add_option("--truth", o->truth, "A generated stack (synth): score the centre line against its tube model");
  cmd->add_option("--reference", o->reference,
                  "With --truth: the registration's reference section, 0-based (default: the registration's, else 0)");
  cmd->add_flag("--force", o->force, "Overwrite the output files");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
