#pragma once
// Checks a JSON value against a template of the same shape (normally a Params struct's defaults
// as JSON): every key of `given` must exist in `defaults` with a compatible type. Lets a file
// reader name the field ("params.regional.levels: must be a whole number, got 2.5") where
// nlohmann's own conversion errors do not.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wsi {

using Json = nlohmann::json;  // as in Json.h (which includes this header through Json.inl)

// Problems as "<path>.<key>: <reason>"; empty if `given` fits. Non-finite numbers are reported.
std::vector<std::string> checkJsonShape(const Json& defaults, const Json& given, const std::string& path);

}  // namespace wsi
