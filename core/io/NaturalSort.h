#pragma once
#include <string>

namespace wsi {

// "Natural" order of names: case-insensitive, runs of digits compared as numbers ("s2" < "s10").
// Equal under that rule, names fall back to plain comparison so the order is total.
bool naturalLess(const std::string& a, const std::string& b);

}  // namespace wsi
