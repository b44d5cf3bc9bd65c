#pragma once
#include "core/common/Error.h"
#include "core/common/Validate.h"

namespace wsi {

template <class T>
T paramsFromJson(const Json& j, const std::string& subject) {
  T value{};
  try {
    value = j.get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(subject, std::string("bad parameter value: ") + e.what());
  }
  check::throwIfInvalid(value.validate(), subject);
  return value;
}

}  // namespace wsi
