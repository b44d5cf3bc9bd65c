#pragma once
#include "core/common/Error.h"
#include "core/common/JsonShape.h"
#include "core/common/Validate.h"

namespace wsi {

template <class T>
T paramsFromJson(const Json& j, const std::string& subject) {
  T value{};
  // The shape first, against the defaults: an unknown (misspelt) key or a number of the wrong kind
  // is named here — a double too large for an int field would be undefined behaviour in get<T>().
  if (!j.is_object()) throw UsageError(subject, "parameters must be a JSON object, got " + std::string(j.type_name()));
  check::throwIfInvalid(checkJsonShape(Json(T{}), j, ""), subject);
  try {
    value = j.get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(subject, std::string("bad parameter value: ") + e.what());
  }
  check::throwIfInvalid(value.validate(), subject);
  return value;
}

}  // namespace wsi
