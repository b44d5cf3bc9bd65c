#pragma once
// The tissue check: after a rigid regional result, a cheap affine MI fit of the same ROI pair (the
// fine stage's, on the ROI rendered small, with its stain gate) says whether the tissue around the
// vessel still moves. A rigid result that the affine fit moves, on average over the box's central
// half, by more than TissueCheckParams::flagShiftPx level-0 px does not follow the tissue: the pair
// is flagged (its estimate kept). It is the agreement between two stages (issue 18 item 4); the
// box check (LocalMisfit.h) abstains on boxes that are mostly lumen or edges, this one does not.
// Measured in docs/benchmark.md ("The tissue check").
#include <limits>
#include <string>
#include <vector>

#include "core/register/FineMI.h"

namespace wsi {

class SlideSource;
struct FineGate;

struct TissueCheckParams {
  bool enabled = true;  // runs only when the fine stage is off (with it, the result is the affine fit)
  // The fit: FineParams with these instead of its own size, iterations and samples.
  int maxSidePx = 384;
  int iterations = 200;
  int samples = 2000;
  double flagShiftPx = 4.0;  // level-0 px: mean shift of the box's central half under the affine fit
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TissueCheckParams, enabled, maxSidePx, iterations, samples, flagShiftPx)

struct TissueCheck {
  StageStatus status = StageStatus::Skipped;  // Ok: measured; Fallback: the fit or its stain gate abstained
  double shiftPx = std::numeric_limits<double>::quiet_NaN();  // level-0 px; NaN unless Ok
  double seconds = 0;
  std::string message;
  bool flagged = false;  // shiftPx above TissueCheckParams::flagShiftPx
};

// The mean distance a 5 × 5 grid over the central half of `box` (level-0 reference px) moves under
// `t`: where the vessel is, and away from the box's corners, which a small rotation error swings.
double centralShiftPx(const Transform& t, const cv::Rect& box);

// The ROI pair at `regional` (moving) and `fixedToRef`, fitted with `fine` as changed by `params`
// (enabled, smaller). Skipped when params.enabled is false.
TissueCheck checkTissue(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& regional, const cv::Rect& box, const FineParams& fine,
                        const TissueCheckParams& params, Progress& progress, const FineGate& gate);

}  // namespace wsi
