// wsistack-cli synth: writes a synthetic serial-section stack with ground truth (core/synth).
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/common/Error.h"
#include "core/common/Validate.h"
#include "core/synth/StackGenerator.h"

namespace wsi::cli {
namespace {

struct SynthOptions {
  std::string out, preset = "demo", paramsFile;
  std::optional<uint64_t> seed;
  std::optional<int> sections, size, vessels;
  std::vector<std::string> stains;
  std::optional<double> lumenContent;
  bool force = false;
};

SynthParams buildParams(const SynthOptions& o) {
  SynthParams p = synthPreset(o.preset);
  if (!o.paramsFile.empty()) {
    Json j = Json(synthPreset(o.preset));
    j.merge_patch(readJsonFile(o.paramsFile));  // the file overrides the preset, key by key
    p = paramsFromJson<SynthParams>(j, o.paramsFile);
  }
  if (o.seed) p.seed = *o.seed;
  if (o.sections) p.sections = *o.sections;
  if (o.size) p.width = p.height = *o.size;
  if (o.vessels) p.vessels = *o.vessels;
  if (!o.stains.empty()) p.stains = o.stains;
  if (o.lumenContent) p.lumenContent = *o.lumenContent;
  check::throwIfInvalid(p.validate(), "synth");
  return p;
}

void run(const SynthOptions& o) {
  const SynthParams p = buildParams(o);
  prepareOutputDir(o.out, o.force);
  ConsoleProgress sink;
  Progress progress(&sink, &cancelToken());
  const SynthGroundTruthSummary s = generateStack(p, o.out, progress);
  std::cout << "wrote " << s.sections << " sections of " << s.width << " x " << s.height << " px (" << p.mpp
            << " um/px, preset " << p.preset << ", seed " << p.seed << ") to " << s.outDir << "\n"
            << "vessels: " << s.vessels << ", tissue artefacts: " << s.artefacts << ", time " << std::fixed
            << std::setprecision(2) << s.seconds << " s\n"
            << "ground truth: " << (std::filesystem::path(s.outDir) / "ground_truth.json").string() << "\n";
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("synth", "Generate a synthetic serial-section stack with ground truth");
  auto o = std::make_shared<SynthOptions>();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--preset", o->preset,
                  "demo (8 x 4096²), bench (12 x 8192²), large (1 x 40000²), tiny (4 x 1024²), "
                  "multistain (8 x 6000², stained in turn cd31-sma, he, cd31, nuclear; lumens with content)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->add_option("--sections", o->sections, "Number of sections");
  cmd->add_option("--size", o->size, "Section side in level-0 px");
  cmd->add_option("--vessels", o->vessels, "Number of main vessel tubes");
  cmd->add_option("--stains", o->stains,
                  "Stain protocols cycled over the sections, comma-separated: "
                  "combined, he, cd31-sma, cd31, nuclear, ki67")
      ->delimiter(',');
  cmd->add_option("--lumen-content", o->lumenContent,
                  "Fraction of the vessels whose lumens hold plasma and red cells (0..1)");
  cmd->add_option("--params", o->paramsFile, "JSON file with SynthParams keys (override the preset)");
  cmd->add_flag("--force", o->force, "Write into a non-empty output folder");
  cmd->callback([o] { run(*o); });
}

}  // namespace wsi::cli
