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

// The value named `s` in a result file; IoError(subject, "<field>: must be one of …") otherwise.
template <NamedEnum E>
E nameInFile(const std::string& s, const std::string& subject, const std::string& field) {
  try {
    return enumFromName<E>(s, subject);
  } catch (const UnknownName& e) {
    throw IoError(subject, field + ": " + e.reason());
  }
}

}  // namespace wsi
