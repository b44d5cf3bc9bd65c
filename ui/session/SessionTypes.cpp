#include "ui/session/SessionTypes.h"

#include <algorithm>

#include "core/common/Error.h"
#include "core/common/Json.h"

namespace wsi::ui {
namespace {

bool sameRois(const std::vector<RoiSpec>& a, const std::vector<RoiSpec>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const RoiSpec& x, const RoiSpec& y) { return x.name == y.name && x.box0 == y.box0; });
}

// The parameters without `reference` (compared on its own).
Json paramsWithoutReference(RegistrationParams p) {
  p.reference = 0;
  return Json(p);
}

}  // namespace

std::vector<StaleReason> inputDifferences(const RunInputs& was, const RunInputs& now) {
  std::vector<StaleReason> out;
  if (was.files != now.files) out.push_back(StaleReason::Slices);
  const bool sameReference = was.reference >= 0 && now.reference >= 0 && size_t(was.reference) < was.files.size() &&
                             size_t(now.reference) < now.files.size() &&
                             was.files[size_t(was.reference)] == now.files[size_t(now.reference)];
  if (!sameReference) out.push_back(StaleReason::Reference);
  if (!sameRois(was.rois, now.rois)) out.push_back(StaleReason::Rois);
  if (paramsWithoutReference(was.params) != paramsWithoutReference(now.params)) out.push_back(StaleReason::Params);
  return out;
}

}  // namespace wsi::ui
