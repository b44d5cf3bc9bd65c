#pragma once
#include <string>

#include "core/metrics/GroundTruth.h"
#include "core/register/RegistrationIo.h"

namespace wsi::cli {

// Scores `t` against `truth`, writes evaluation.json and evaluation.csv into `outDir`, prints the
// summary table to stdout.
void evaluateAndWrite(const GroundTruth& truth, const StackTransforms& t, const std::string& outDir);

}  // namespace wsi::cli
