#include "core/register/FineStage.h"

#include <algorithm>

#include "core/register/WarpedRegion.h"

namespace wsi {

FineResult runFineStage(const SlideSource& fixed, const Transform& fixedToRef, const SlideSource& moving,
                        const Transform& movingToRef, const cv::Rect& roi0, const FineParams& params,
                        Progress& progress) {
  FineResult skipped;
  skipped.status = StageStatus::Skipped;
  if (!params.enabled) return skipped;
  const cv::Rect2d roi(roi0);
  const int side = std::max(roi0.width, roi0.height);
  const double ds = params.maxSidePx > 0 && side > params.maxSidePx ? double(side) / params.maxSidePx : 1.0;
  FineInput in;
  const cv::Mat f = renderWarped(fixed, fixedToRef, ds, roi);
  in.fixedGrey = luminance(f);
  in.movingGrey = luminance(renderWarped(moving, movingToRef, ds, roi));
  in.fixedMask = in.fixedGrey < 250.f;  // exclude what lies outside the fixed slice
  FineResult r = registerFineMI(in, params, progress);
  r.downsample = ds;
  return r;
}

Transform fineToLevel0(const FineResult& fine, const cv::Rect& roi0) {
  // ROI-local px at `downsample` -> level-0 px (Transform.h: pixel centres).
  return rigid(0, roi0.x, roi0.y) * levelToLevel0(fine.movingToFixed, fine.downsample) * rigid(0, -roi0.x, -roi0.y);
}

}  // namespace wsi
