#include "core/register/FineStage.h"

#include "core/register/WarpedRegion.h"

namespace wsi {

FineResult runFineStage(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& movingToRef, const cv::Rect& roi0, const FineParams& params,
                        Progress& progress) {
  FineResult skipped;
  skipped.status = StageStatus::Skipped;
  if (!params.enabled) return skipped;
  const cv::Rect2d roi(roi0);
  FineInput in;
  const cv::Mat f = renderWarped(fixed, fixedToRef, 1.0, roi);
  in.fixedGrey = luminance(f);
  in.movingGrey = luminance(renderWarped(moving, movingToRef, 1.0, roi));
  in.fixedMask = in.fixedGrey < 250.f;  // exclude what lies outside the fixed slice
  return registerFineMI(in, params, progress);
}

Transform fineToLevel0(const FineResult& fine, const cv::Rect& roi0) {
  return rigid(0, roi0.x, roi0.y) * fine.movingToFixed * rigid(0, -roi0.x, -roi0.y);
}

}  // namespace wsi
