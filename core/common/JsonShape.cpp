#include "core/common/JsonShape.h"

#include <algorithm>
#include <cmath>

namespace wsi {
namespace {

std::string typeWord(const Json& j) {
  if (j.is_boolean()) return "true/false";
  if (j.is_number_integer() || j.is_number_unsigned()) return "a whole number";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "a list";
  if (j.is_object()) return "an object";
  return "null";
}

bool compatible(const Json& want, const Json& got) {
  if (want.is_number_float()) return got.is_number();
  if (want.is_number_integer() || want.is_number_unsigned()) return got.is_number_integer() || got.is_number_unsigned();
  if (want.is_null()) return true;
  return want.type() == got.type();
}

void walk(const Json& want, const Json& got, const std::string& path, std::vector<std::string>& out) {
  if (!compatible(want, got)) {
    out.push_back(path + ": must be " + typeWord(want) + ", got " + got.dump());
    return;
  }
  if (got.is_number_float() && !std::isfinite(got.get<double>())) {
    out.push_back(path + ": must be a finite number, got " + got.dump());
    return;
  }
  if (got.is_number_unsigned() && want.is_number_integer() && got.get<std::uint64_t>() > (1ull << 31)) {
    out.push_back(path + ": too large, got " + got.dump());
    return;
  }
  if (!got.is_object()) return;
  for (auto it = got.begin(); it != got.end(); ++it) {
    const std::string sub = path.empty() ? it.key() : path + "." + it.key();
    if (!want.contains(it.key())) out.push_back(sub + ": unknown key");
    else walk(want.at(it.key()), it.value(), sub, out);
  }
}

// The refused name where `defaults` holds a name of the refused enum: reported with its key, and
// replaced by the default so that parsing goes on.
void replaceRefused(const Json& defaults, Json& given, const std::string& path, const UnknownName& refused,
                    std::vector<std::string>& out) {
  if (given.is_object() && defaults.is_object()) {
    for (auto it = given.begin(); it != given.end(); ++it)
      if (defaults.contains(it.key()))
        replaceRefused(defaults.at(it.key()), it.value(), path.empty() ? it.key() : path + "." + it.key(), refused,
                       out);
    return;
  }
  if (!given.is_string() || !defaults.is_string() || given.get_ref<const std::string&>() != refused.value()) return;
  const std::vector<std::string>& names = refused.names();
  if (std::find(names.begin(), names.end(), defaults.get_ref<const std::string&>()) == names.end()) return;
  out.push_back(path + ": " + refused.reason());
  given = defaults;
}

}  // namespace

int replaceRefusedName(const Json& defaults, Json& given, const UnknownName& refused, std::vector<std::string>& out) {
  const size_t before = out.size();
  replaceRefused(defaults, given, "", refused, out);
  return int(out.size() - before);
}

std::vector<std::string> checkJsonShape(const Json& defaults, const Json& given, const std::string& path) {
  std::vector<std::string> out;
  walk(defaults, given, path, out);
  return out;
}

}  // namespace wsi
