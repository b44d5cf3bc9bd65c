#pragma once
// Checks a JSON value against a template of the same shape (normally a Params struct's defaults
// as JSON): every key of `given` must exist in `defaults` with a compatible type. Lets a file
// reader name the field ("params.regional.levels: must be a whole number, got 2.5") where
// nlohmann's own conversion errors do not.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/EnumNames.h"

namespace wsi {

using Json = nlohmann::json;  // as in Json.h (which includes this header through Json.inl)

// Problems as "<path>.<key>: <reason>"; empty if `given` fits. Non-finite numbers are reported.
std::vector<std::string> checkJsonShape(const Json& defaults, const Json& given, const std::string& path);

// An enum's name refused while parsing (nlohmann does not say at which key): finds the keys where
// `given` holds the refused name and `defaults` a name of the same enum, appends "<key>: must be one
// of …" for each to `out` and puts the default there, so that parsing can go on to the next
// problem. Returns how many keys it replaced (0: not found).
int replaceRefusedName(const Json& defaults, Json& given, const UnknownName& refused, std::vector<std::string>& out);

}  // namespace wsi
