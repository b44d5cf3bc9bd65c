#pragma once
// Small helpers for Params::validate(): each appends "name: must be …, got …" when violated.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace wsi::check {

// A number as validate() messages print it (%g).
inline std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class T>
std::string str(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class T>
void range(std::vector<std::string>& out, const std::string& name, T v, T lo, T hi) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      out.push_back(name + ": must be a finite number, got " + str(v));
      return;
    }
  }
  if (v < lo || v > hi) out.push_back(name + ": must be in [" + str(lo) + ", " + str(hi) + "], got " + str(v));
}

// Prefixes every problem of a nested struct with "prefix.".
inline void nested(std::vector<std::string>& out, const std::string& prefix, const std::vector<std::string>& in) {
  for (const auto& p : in) out.push_back(prefix + "." + p);
}

// Throws UsageError(subject) listing every problem, one a line; does nothing when there are none.
void throwIfInvalid(const std::vector<std::string>& problems, const std::string& subject);

}  // namespace wsi::check
