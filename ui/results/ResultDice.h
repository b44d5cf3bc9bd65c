#pragma once
// Pairwise Dice per ROI of a registration result against a generated stack's ground truth
// (core/metrics). Plain C++ (reads masks: call it off the GUI thread).
#include <string>
#include <vector>

#include "core/register/StackRegistrar.h"

namespace wsi::ui {

// [roi][k] = Dice(slice k, slice k+1) after the last stage that ran (fine, else regional, else
// whole tissue). Throws IoError / UsageError like core's evaluator.
std::vector<std::vector<double>> diceFromGroundTruth(const StackRegistration& reg, const std::string& truthDir);

}  // namespace wsi::ui
