#include "core/common/Validate.h"

#include "core/common/Error.h"

namespace wsi::check {

void throwIfInvalid(const std::vector<std::string>& problems, const std::string& subject) {
  if (problems.empty()) return;
  std::string msg = "invalid parameters:";
  for (const auto& p : problems) msg += "\n  " + p;
  throw UsageError(subject, msg);
}

}  // namespace wsi::check
