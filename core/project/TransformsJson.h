#pragma once
// transforms.json content (as written by transformsToJson) parsed from memory, for the project file
// that embeds it. Same fields and checks as readTransformsJson (core/register/RegistrationIo).
#include <string>

#include "core/common/Json.h"
#include "core/register/RegistrationIo.h"

namespace wsi {

// Throws IoError(subject, …) on malformed content, NaN/inf, inconsistent counts or a reference
// out of range.
LoadedTransforms transformsFromJson(const Json& j, const std::string& subject);

}  // namespace wsi
