#pragma once
// Scores a registration result (transforms.json) against a generated stack's ground truth, for
// every stage variant present: none, whole-tissue, regional, fine and the true-transform ceiling.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/metrics/Evaluation.h"
#include "core/register/RegistrationIo.h"

namespace wsi {

struct RegistrationEvaluation {
  std::vector<VesselEvaluation> vessels;
  Json toJson() const;
  std::string toCsv() const;    // one row per vessel, pair and variant
  std::string summary() const;  // short human-readable table
};

// `withFine`: also score the final (after fine) transforms as variant "fine".
RegistrationEvaluation evaluateRegistration(const GroundTruth& truth, const StackTransforms& t, bool withFine);

}  // namespace wsi
