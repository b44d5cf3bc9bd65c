#pragma once
#include "core/common/Error.h"

namespace wsi {

template <class T>
T paramsFromJson(const Json& j, const std::string& subject) {
  T value{};
  try {
    value = j.get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(subject, std::string("bad parameter value: ") + e.what());
  }
  const std::vector<std::string> problems = value.validate();
  if (!problems.empty()) {
    std::string msg = "invalid parameters:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw UsageError(subject, msg);
  }
  return value;
}

}  // namespace wsi
