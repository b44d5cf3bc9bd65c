#pragma once
// One name table per enum, and everything else from it: toString, the parser that refuses an
// unknown name (listing the names) and the JSON mapping (the name as a string). The table lives
// next to its enum:
//   template <> struct EnumNames<FitModel> {
//     static constexpr std::pair<FitModel, std::string_view> names[] = {{FitModel::Rigid, "rigid"}, …};
//   };
// Written here because nlohmann's NLOHMANN_JSON_SERIALIZE_ENUM reads an unknown name as the first
// value without a word. paramsFromJson (Json.inl) reports every refused name with its key.
// Qt Test: QCOMPARE of two such values is ambiguous (QTest::toString against this one, which
// returns a literal QTest must not free); compare with QVERIFY2(a == b, toString(a)).
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/Error.h"

namespace wsi {

template <class E>
struct EnumNames;  // specialised for each named enum

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::names;
};

// A name that is not one of the enum's: UsageError("must be one of a, b, got \"x\"").
class UnknownName : public UsageError {
 public:
  UnknownName(std::string subject, std::string value, std::vector<std::string> names);
  const std::string& value() const { return m_value; }
  const std::vector<std::string>& names() const { return m_names; }

 private:
  std::string m_value;
  std::vector<std::string> m_names;
};

template <NamedEnum E>
std::vector<std::string> namesOf() {
  std::vector<std::string> out;
  for (const auto& [e, n] : EnumNames<E>::names) out.emplace_back(n);
  return out;
}

template <NamedEnum E>
const char* toString(E value) {
  for (const auto& [e, n] : EnumNames<E>::names)
    if (e == value) return n.data();  // the table's literals are NUL-terminated
  return "?";
}

// The value named `name`; nothing when the table has no such name.
template <NamedEnum E>
std::optional<E> findName(std::string_view name) {
  for (const auto& [e, n] : EnumNames<E>::names)
    if (n == name) return e;
  return std::nullopt;
}

// UnknownName(subject, …) when `name` is not in the table.
template <NamedEnum E>
E enumFromName(std::string_view name, const std::string& subject) {
  if (const std::optional<E> e = findName<E>(name)) return *e;
  throw UnknownName(subject, std::string(name), namesOf<E>());
}

// The JSON mapping, found by nlohmann through argument-dependent lookup.
template <NamedEnum E>
void to_json(nlohmann::json& j, E value) {
  j = toString(value);
}
template <NamedEnum E>
void from_json(const nlohmann::json& j, E& value) {
  if (!j.is_string()) throw UnknownName({}, j.dump(), namesOf<E>());
  value = enumFromName<E>(j.get_ref<const std::string&>(), {});
}

}  // namespace wsi
