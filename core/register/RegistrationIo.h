#pragma once
// Files written next to every registration: transforms.json (per slice and ROI: the 3x3 level-0
// matrix into the reference frame, status, confidence), report.json/report.csv (per pair: stage
// statuses, costs, matches, times) and params.json (the parameters used).
#include <string>

#include "core/common/Json.h"
#include "core/register/StackRegistrar.h"

namespace wsi {

Json transformsToJson(const StackRegistration& reg, const RegistrationParams& params);
Json reportToJson(const StackRegistration& reg);
std::string reportToCsv(const StackRegistration& reg);

// Throws IoError (file named) on malformed content, NaN/inf or inconsistent counts, and (field
// named) on a matrix no registration produces: singular, scale or shift absurd
// (core/register/TransformPlausibility.h).
StackTransforms readTransformsJson(const std::string& path);
// The same from JSON in memory (a project file embeds transforms.json); `subject` names the source.
StackTransforms transformsFromJson(const Json& j, const std::string& subject);

// The transforms of a registration in memory as readTransformsJson would give them back (ROI
// status and confidence filled in).
StackTransforms storedTransforms(const StackRegistration& reg);

// Writes the four files into `dir` (created if missing), each atomically.
void writeRegistration(const std::string& dir, const StackRegistration& reg, const RegistrationParams& params);

}  // namespace wsi
