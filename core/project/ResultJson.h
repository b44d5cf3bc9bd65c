#pragma once
// Rebuilds a StackRegistration from the JSON written next to it (transforms.json + report.json, as
// embedded in a project file), so that a reopened project shows its results again. What the JSON
// does not hold stays at its default: level-0 sizes (0x0), per-level estimates and keypoint
// positions; whole-tissue and regional matrices per pair are not restored (the chains are).
#include <string>

#include "core/common/Json.h"
#include "core/register/StackRegistrar.h"

namespace wsi {

// `report` may be null (then no pairs). Throws IoError(subject, "<field>: …") on malformed content.
StackRegistration registrationFromJson(const Json& transforms, const Json& report, const std::string& subject);

// "ok" / "fallback" / "failed" / "skipped"; IoError(subject, field…) otherwise.
StageStatus stageStatusFromString(const std::string& s, const std::string& subject, const std::string& field);

}  // namespace wsi
