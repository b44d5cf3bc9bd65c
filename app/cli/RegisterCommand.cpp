#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "app/cli/EvaluateSupport.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/io/SlideFactory.h"
#include "core/metrics/Dice.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/RegistrationIo.h"

namespace wsi::cli {
namespace {

struct RegisterOptions {
  std::vector<std::string> stack;
  std::vector<std::string> rois;
  std::string roisFrom, paramsFile, masks, out;
  int reference = -1;
  bool fine = false, wholeOnly = false, force = false, quiet = false;
};

RegistrationParams collectParams(const RegisterOptions& o) {
  RegistrationParams p;
  if (!o.paramsFile.empty()) p = paramsFromJson<RegistrationParams>(readJsonFile(o.paramsFile), o.paramsFile);
  if (o.reference >= 0) p.reference = o.reference;
  if (o.fine) p.fine.enabled = true;
  if (o.wholeOnly) p.regionalEnabled = false;
  check::throwIfInvalid(p.validate(), o.paramsFile.empty() ? "parameters" : o.paramsFile);
  return p;
}

// With --whole-only and no box, one ROI "whole": the reference slide's level 0 (transforms.json
// then holds the whole-tissue transforms, as every reader expects a ROI). `reference`: the
// parameters' (--reference, else the --params file's).
std::vector<RoiSpec> collectRois(const RegisterOptions& o, const std::vector<std::string>& files, int reference) {
  std::vector<RoiSpec> rois = parseRois(o.rois);
  if (!o.roisFrom.empty())
    for (const auto& v : readGroundTruth(o.roisFrom).vessels) rois.push_back({v.id, v.roi});
  if (rois.empty() && o.wholeOnly) {
    if (reference < 0 || size_t(reference) >= files.size())
      throw UsageError("reference", "slice " + std::to_string(reference) + " does not exist (the stack has " +
                                        std::to_string(files.size()) + " slices, counted from 0)");
    rois.push_back({"whole", cv::Rect(cv::Point(0, 0), openSlide(files[size_t(reference)])->levelSize(0))});
  }
  if (rois.empty())
    throw UsageError("register", "give at least one --roi x,y,w,h[,name] (or --rois-from DIR, or --whole-only)");
  return rois;
}

// Why a pair was flagged, in one line: the pair's own message, else each ROI level that kept its
// estimate ("v2 level 3 few-matches") or whose box still moves inside ("v1 deformed 6.2 px",
// "v3 tissue-moves 5.1 px").
std::string flagReason(const StackRegistration& reg, const PairReport& p) {
  if (!p.message.empty()) return p.message;
  std::string why;
  for (size_t r = 0; r < p.regional.size(); ++r)
    for (const auto& l : p.regional[r].levels) {
      if (l.issue == LevelIssue::None) continue;
      const LocalMisfit& m = p.regional[r].misfit;
      char px[32] = "";
      if (l.issue == LevelIssue::Misaligned || l.issue == LevelIssue::Deformed)
        std::snprintf(px, sizeof px, " %.1f px", l.issue == LevelIssue::Misaligned ? m.medianPx : m.secondPx);
      else if (l.issue == LevelIssue::TissueMoves && r < p.tissue.size())
        std::snprintf(px, sizeof px, " %.1f px", p.tissue[r].shiftPx);
      why += (why.empty() ? "" : ", ") + reg.rois[r].name + (l.level >= 0 ? " level " + std::to_string(l.level) : "") +
             " " + toString(l.issue) + px;
    }
  return why.empty() ? "a stage fell back" : why;
}

// With stack.skipPairs: how far the pairs lie from the joint solution, and the worst one.
void printStackSummary(const StackRegistration& reg) {
  std::vector<double> residuals;
  int skips = 0;
  const PairReport* worst = nullptr;
  size_t worstRoi = 0;
  for (const auto& p : reg.pairs)
    for (size_t r = 0; r < p.stack.size(); ++r) {
      residuals.push_back(p.stack[r].residualPx);
      skips += p.stack[r].skipStatus == StageStatus::Ok;
      if (!worst || p.stack[r].residualPx > worst->stack[worstRoi].residualPx) worst = &p, worstRoi = r;
    }
  if (!worst || skips == 0) return;
  std::printf(
      "stack-level solution over %d skip pair(s): pair residual median %.1f px, largest %.1f px (%s, slice %d "
      "onto %d)\n",
      skips, median(residuals), worst->stack[worstRoi].residualPx, reg.rois[worstRoi].name.c_str(), worst->moving + 1,
      worst->fixed + 1);
}

// Boxes registered on an enlarged context (RegionalParams::minContextPx), once per ROI.
void printContexts(const StackRegistration& reg) {
  for (size_t r = 0; r < reg.rois.size(); ++r)
    for (const auto& p : reg.pairs)
      if (r < p.regional.size() && p.regional[r].context0.area() > 0) {
        const cv::Rect& c = p.regional[r].context0;
        std::printf("%s: a %d x %d px box, registered on a %d x %d px context around it\n", reg.rois[r].name.c_str(),
                    reg.rois[r].box0.width, reg.rois[r].box0.height, c.width, c.height);
        break;
      }
}

void printSummary(const StackRegistration& reg) {
  int flagged = 0, failed = 0;
  for (const auto& p : reg.pairs)
    flagged += p.status == StageStatus::Fallback, failed += p.status == StageStatus::Failed;
  std::printf("registered %zu slices around %zu ROI(s) in %.1f s (%.2f s per pair); %d pair(s) flagged, %d failed\n",
              reg.files.size(), reg.rois.size(), reg.seconds, reg.seconds / std::max<size_t>(1, reg.pairs.size()),
              flagged, failed);
  for (const auto& p : reg.pairs)
    if (p.status != StageStatus::Ok)
      std::printf("  %s: slice %d onto %d: %s\n", p.status == StageStatus::Failed ? "failed" : "check", p.moving + 1,
                  p.fixed + 1, flagReason(reg, p).c_str());
  printStackSummary(reg);
  printContexts(reg);
}

void run(const RegisterOptions& o) {
  const std::vector<std::string> files = stackFiles(o.stack);
  const RegistrationParams params = collectParams(o);
  for (const std::string& note : params.notes()) std::fprintf(stderr, "note: %s\n", note.c_str());
  const std::vector<RoiSpec> rois = collectRois(o, files, params.reference);
  prepareOutputDir(o.out, o.force);
  ConsoleProgress sink(o.quiet);
  Progress progress(&sink, &cancelToken());
  const StackRegistration reg = registerStack(files, rois, params, progress);
  writeRegistration(o.out, reg, params);
  printSummary(reg);
  if (!o.masks.empty()) {
    const GroundTruth truth = readGroundTruth(o.masks);
    evaluateAndWrite(truth, readTransformsJson((std::filesystem::path(o.out) / "transforms.json").string()), o.out);
  }
  for (const auto& p : reg.pairs)
    if (p.status == StageStatus::Failed) exitCode() = kPartial;
}

}  // namespace

void addRegisterCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("register", "Register a stack around one or more ROIs");
  auto o = std::make_shared<RegisterOptions>();
  cmd->add_option("--stack", o->stack, "A folder of slides, or the slide files in order")->required();
  cmd->add_option("--roi", o->rois, "ROI box in level-0 px of the reference slice: x,y,w,h[,name] (repeatable)");
  cmd->add_option("--rois-from", o->roisFrom, "Take the ROIs from a generated stack's ground_truth.json folder");
  cmd->add_option("--reference", o->reference, "Index of the reference slice (default 0)");
  cmd->add_option("--params", o->paramsFile, "Parameter file (JSON, as written to params.json)");
  cmd->add_flag("--fine", o->fine, "Run the optional fine affine MI stage");
  cmd->add_flag(
      "--whole-only", o->wholeOnly,
      "Whole-tissue registration only (no regional stage; without --roi, one ROI 'whole': the reference slide)");
  cmd->add_option("--masks", o->masks,
                  "Folder with lumen masks and ground_truth.json (a generated stack) to report Dice");
  cmd->add_option("--out", o->out, "Output folder for transforms.json, params.json, report.csv/json")->required();
  cmd->add_flag("--force", o->force, "Write into a non-empty output folder");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
