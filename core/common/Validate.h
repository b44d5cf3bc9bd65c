#pragma once
// Small helpers for Params::validate(): each appends "name: must be …, got …" when violated.
#include <cmath>
#include <initializer_list>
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

// Which ends of a range belong to it: [lo, hi], (lo, hi], [lo, hi), (lo, hi).
enum class Ends { Closed, OpenLow, OpenHigh, Open };

template <class T>
bool finite(std::vector<std::string>& out, const std::string& name, T v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      out.push_back(name + ": must be a finite number, got " + str(v));
      return false;
    }
  }
  return true;
}

template <class T>
void range(std::vector<std::string>& out, const std::string& name, T v, T lo, T hi, Ends ends = Ends::Closed) {
  if (!finite(out, name, v)) return;
  const bool openLow = ends == Ends::OpenLow || ends == Ends::Open,
             openHigh = ends == Ends::OpenHigh || ends == Ends::Open;
  if (v < lo || v > hi || (openLow && v == lo) || (openHigh && v == hi))
    out.push_back(name + ": must be in " + (openLow ? "(" : "[") + str(lo) + ", " + str(hi) + (openHigh ? ")" : "]") +
                  ", got " + str(v));
}

template <class T>
void atLeast(std::vector<std::string>& out, const std::string& name, T v, T lo) {
  if (finite(out, name, v) && !(v >= lo)) out.push_back(name + ": must be >= " + str(lo) + ", got " + str(v));
}

template <class T>
void above(std::vector<std::string>& out, const std::string& name, T v, T lo) {
  if (finite(out, name, v) && !(v > lo)) out.push_back(name + ": must be > " + str(lo) + ", got " + str(v));
}

// 0 switches the setting off; anything else must be at least `lo`.
template <class T>
void zeroOrAtLeast(std::vector<std::string>& out, const std::string& name, T v, T lo) {
  if (v != 0 && !(v >= lo)) out.push_back(name + ": must be 0 or >= " + str(lo) + ", got " + str(v));
}

template <class T>
void among(std::vector<std::string>& out, const std::string& name, T v, std::initializer_list<T> allowed) {
  std::string list;
  for (const T& a : allowed) {
    if (v == a) return;
    list += (list.empty() ? "" : ", ") + str(a);
  }
  out.push_back(name + ": must be one of " + list + ", got " + str(v));
}

// Prefixes every problem of a nested struct with "prefix.".
inline void nested(std::vector<std::string>& out, const std::string& prefix, const std::vector<std::string>& in) {
  for (const auto& p : in) out.push_back(prefix + "." + p);
}

// Throws UsageError(subject) listing every problem, one a line; does nothing when there are none.
void throwIfInvalid(const std::vector<std::string>& problems, const std::string& subject);

}  // namespace wsi::check
