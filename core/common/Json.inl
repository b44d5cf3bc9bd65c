#pragma once
#include "core/common/Error.h"
#include "core/common/JsonShape.h"
#include "core/common/Validate.h"

namespace wsi {

template <class T>
std::vector<std::string> readParams(const Json& j, T& value) {
  if (!j.is_object()) return {"parameters must be a JSON object, got " + std::string(j.type_name())};
  // The shape first, against the defaults: an unknown (misspelt) key or a number of the wrong kind
  // is named here — a double too large for an int field would be undefined behaviour in get<T>().
  const Json defaults = Json(T{});
  std::vector<std::string> problems = checkJsonShape(defaults, j, "");
  if (!problems.empty()) return problems;
  Json given = j;
  for (;;) {  // once per refused enum name, so that every one is reported with its key
    try {
      value = given.get<T>();
      break;
    } catch (const UnknownName& e) {
      if (replaceRefusedName(defaults, given, e, problems) == 0) return {e.reason()};
    } catch (const nlohmann::json::exception& e) {
      return {std::string("bad parameter value: ") + e.what()};
    }
  }
  const std::vector<std::string> invalid = value.validate();
  problems.insert(problems.end(), invalid.begin(), invalid.end());
  return problems;
}

template <class T>
T paramsFromJson(const Json& j, const std::string& subject) {
  T value{};
  check::throwIfInvalid(readParams(j, value), subject);
  return value;
}

}  // namespace wsi
