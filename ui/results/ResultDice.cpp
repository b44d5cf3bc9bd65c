#include "ui/results/ResultDice.h"

#include "core/metrics/RegistrationEvaluation.h"
#include "core/register/RegistrationIo.h"

namespace wsi::ui {

std::vector<std::vector<double>> diceFromGroundTruth(const StackRegistration& reg, const std::string& truthDir) {
  const RegistrationEvaluation ev = evaluateRegistration(readGroundTruth(truthDir), reg, false);
  std::vector<std::vector<double>> out;
  for (const auto& v : ev.vessels) {
    const VariantScore* best = nullptr;
    for (const char* name : {"fine", "regional", "whole-tissue"}) {
      for (const auto& s : v.variants)
        if (s.variant == name) best = &s;
      if (best) break;
    }
    out.push_back(best ? best->pairDice : std::vector<double>{});
  }
  return out;
}

}  // namespace wsi::ui
