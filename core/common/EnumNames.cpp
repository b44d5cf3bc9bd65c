#include "core/common/EnumNames.h"

namespace wsi {
namespace {

std::string refusal(const std::string& value, const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "must be one of " + list + ", got \"" + value + "\"";
}

}  // namespace

UnknownName::UnknownName(std::string subject, std::string value, std::vector<std::string> names)
    : UsageError(std::move(subject), refusal(value, names)), m_value(std::move(value)), m_names(std::move(names)) {}

}  // namespace wsi
