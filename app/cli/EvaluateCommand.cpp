#include <filesystem>
#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/EvaluateSupport.h"
#include "core/metrics/RegistrationEvaluation.h"

namespace wsi::cli {

void evaluateAndWrite(const GroundTruth& truth, const StackTransforms& t, const std::string& outDir) {
  const RegistrationEvaluation ev = evaluateRegistration(truth, t, false);
  const std::filesystem::path d(outDir);
  writeJsonFile((d / "evaluation.json").string(), ev.toJson());
  writeTextFile((d / "evaluation.csv").string(), ev.toCsv());
  std::cout << ev.summary();
}

void addEvaluateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "Score a registration against a generated stack's ground truth");
  auto stack = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--stack", *stack, "The generated stack folder (with ground_truth.json)")->required();
  cmd->add_option("--out", *out, "The registration's output folder (with transforms.json)")->required();
  cmd->callback([stack, out] {
    const GroundTruth truth = readGroundTruth(*stack);
    evaluateAndWrite(truth, readTransformsJson((std::filesystem::path(*out) / "transforms.json").string()), *out);
  });
}

}  // namespace wsi::cli
