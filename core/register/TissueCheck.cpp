#include "core/register/TissueCheck.h"

#include <cstdio>

#include "core/common/Validate.h"
#include "core/register/FineStage.h"

namespace wsi {

std::vector<std::string> TissueCheckParams::validate() const {
  std::vector<std::string> out;
  check::range(out, "maxSidePx", maxSidePx, 64, 4096);
  check::range(out, "iterations", iterations, 1, 100000);
  check::range(out, "samples", samples, 100, 1000000);
  check::range(out, "flagShiftPx", flagShiftPx, 0.1, 1000.0);
  return out;
}

double centralShiftPx(const Transform& t, const cv::Rect& box) {
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  double sum = 0;
  int n = 0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j, ++n) {
      const cv::Point2d p(cx + i * box.width / 8.0, cy + j * box.height / 8.0);
      sum += cv::norm(apply(t, p) - p);
    }
  return sum / n;
}

TissueCheck checkTissue(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& regional, const cv::Rect& box, const FineParams& fine,
                        const TissueCheckParams& params, Progress& progress, const FineGate& gate) {
  TissueCheck out;
  if (!params.enabled) return out;
  FineParams p = fine;
  p.enabled = true;
  p.maxSidePx = params.maxSidePx;
  p.iterations = params.iterations;
  p.samples = params.samples;
  const FineResult fit = runFineStage(fixed, fixedToRef, moving, regional, box, p, progress, gate);
  out.seconds = fit.seconds;
  if (fit.status == StageStatus::Fallback && fit.noGain) {  // no affine map beats the rigid result
    out.status = StageStatus::Ok;
    out.shiftPx = 0;
    out.message = "the affine fit found nothing better than the rigid result";
    return out;
  }
  if (fit.status != StageStatus::Ok) {
    out.status = StageStatus::Fallback;
    out.message = "no affine fit to compare with: " + fit.message;
    return out;
  }
  out.status = StageStatus::Ok;
  out.shiftPx = centralShiftPx(fineToLevel0(fit, box), box);
  out.flagged = out.shiftPx > params.flagShiftPx;
  if (out.flagged) {
    char text[220];
    std::snprintf(text, sizeof text,
                  "an affine fit moves the tissue around the vessel %.1f px from the rigid result (mean over the "
                  "box's central half): deformed tissue or a wrong pair; estimate kept",
                  out.shiftPx);
    out.message = text;
  }
  return out;
}

}  // namespace wsi
