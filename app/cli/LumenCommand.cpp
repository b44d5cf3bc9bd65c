// wsistack-cli lumen: lumen masks for a finished registration (segmented or imported), written as
// registered mask folders plus dice.csv/dice.json.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/lumen/LumenDice.h"
#include "core/lumen/LumenSegmenter.h"
#include "core/lumen/MaskFolder.h"
#include "core/lumen/MaskImport.h"

namespace wsi::cli {
namespace {
namespace fs = std::filesystem;

struct LumenOptions {
  std::string registration, out, paramsFile, importDir, seed;
  std::vector<std::string> rois;
  MaskImportParams import;
  double downsample = 0;
  bool force = false, quiet = false;
};

std::optional<cv::Point2d> parseSeed(const std::string& text) {
  if (text.empty()) return std::nullopt;
  double x = 0, y = 0;
  char comma = 0, rest = 0;
  std::istringstream s(text);
  if (!(s >> x >> comma >> y) || comma != ',' || (s >> rest))
    throw UsageError("--seed " + text, "expected x,y in reference level-0 px");
  return cv::Point2d(x, y);
}

std::vector<int> selectRois(const StackTransforms& t, const LumenOptions& o) {
  std::vector<int> out;
  if (o.rois.empty())
    for (size_t r = 0; r < t.rois.size(); ++r) out.push_back(int(r));
  for (const auto& name : o.rois) out.push_back(findRoi(t.rois, name));
  if (out.size() > 1 && !o.seed.empty()) throw UsageError("--seed", "a seed needs a single --roi");
  return out;
}

RegisteredMasks importFor(const RoiFrame& frame, const LumenOptions& o) {
  MaskImportReport report = matchMaskFiles(frame.files, o.importDir, o.import, frame.roi.name);
  RegisteredMasks masks = importMasks(frame, report, o.import);
  std::printf("ROI %s: %s", frame.roi.name.c_str(), report.text().c_str());
  for (const auto& m : report.sections)
    if (m.warning) std::fprintf(stderr, "wsistack-cli: warning: %s: %s\n", m.maskFile.c_str(), m.note.c_str());
  return masks;
}

LumenStack segmentFor(const RoiFrame& frame, const LumenOptions& o, Progress& progress) {
  LumenParams p;
  if (!o.paramsFile.empty()) p = paramsFromJson<LumenParams>(readJsonFile(o.paramsFile), o.paramsFile);
  LumenStack lumen = segmentLumen(frame, p, progress, parseSeed(o.seed));
  const std::vector<LumenSectionReport>& reports = lumen.reports;
  std::printf("ROI %s: segmented %zu section(s) at downsample %g\n", frame.roi.name.c_str(), reports.size(),
              frame.downsample);
  for (size_t k = 0; k < reports.size(); ++k) std::printf("  section %zu: %s\n", k + 1, reports[k].text().c_str());
  int missing = 0;
  for (const auto& r : reports) missing += r.status == LumenStatus::None || r.status == LumenStatus::Unreadable;
  if (const int flagged = flaggedCount(reports); flagged > 0 || missing > 0)
    std::fprintf(stderr, "wsistack-cli: warning: ROI %s: %d section(s) flagged, %d without a lumen (see masks.json)\n",
                 frame.roi.name.c_str(), flagged, missing);
  return lumen;
}

void run(const LumenOptions& o) {
  const fs::path regDir(o.registration);
  const StackTransforms t = readTransformsJson((regDir / "transforms.json").string());
  const std::vector<int> rois = selectRois(t, o);
  if (!o.importDir.empty()) check::throwIfInvalid(o.import.validate(), "mask import options");
  parseSeed(o.seed);
  prepareOutputDir(o.out, o.force);
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  std::vector<RoiDice> dice;
  for (int r : rois) {
    const RoiFrame frame = roiFrame(t, r, o.downsample);
    const LumenStack lumen = o.importDir.empty() ? segmentFor(frame, o, progress) : LumenStack{importFor(frame, o), {}};
    const RegisteredMasks& masks = lumen.masks;
    writeMaskFolder((fs::path(o.out) / frame.roi.name).string(), masks, frame.files, lumen.reports);
    dice.push_back(consecutiveDice(masks));
    std::printf("ROI %s: Dice of consecutive sections %.4f ± %.4f (%d pair(s))\n", frame.roi.name.c_str(),
                dice.back().stats.mean, dice.back().stats.std, dice.back().stats.count);
  }
  writeDice(o.out, dice);
}

}  // namespace

void addLumenCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("lumen", "Lumen masks of a registration (segmented or imported) and their Dice");
  auto o = std::make_shared<LumenOptions>();
  cmd->add_option("--registration", o->registration, "Folder written by 'register --out' (transforms.json)")
      ->required();
  cmd->add_option("--roi", o->rois, "ROI name (or 0-based index) to process (repeatable; default: all)");
  cmd->add_option("--downsample", o->downsample, "Level-0 px per mask px (default: ROI side <= 512 px)");
  cmd->add_option("--seed", o->seed, "Seed x,y in reference level-0 px (default: the ROI centre)");
  cmd->add_option("--params", o->paramsFile, "Segmentation parameters (JSON, LumenParams keys)");
  cmd->add_option("--import-masks", o->importDir, "Import masks from this folder instead of segmenting");
  cmd->add_option("--pattern", o->import.pattern,
                  "Mask file name: {stem}, {index}, {index0}, {index2}, {roi}, or 'order'")
      ->capture_default_str();
  addEnumOption(cmd, "--mask-frame", o->import.frame, "full-slide (any level, scaled) or roi (registered ROI box)");
  cmd->add_option("--out", o->out, "Output folder: <roi>/masks.json + section-NN.png, dice.csv, dice.json")->required();
  cmd->add_flag("--force", o->force, "Write into a non-empty output folder");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
