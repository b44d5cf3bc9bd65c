#pragma once
// How far the tissue inside a registered box still moves once the pair's rigid transform is
// applied: the box is cut into a 3×3 grid of overlapping blocks (half the box side, a quarter
// apart) and each block of the fixed image is matched (normalised cross-correlation over a bounded
// search window) against the same block of the warped moving one. A folded, compressed or torn section leaves the
// blocks moving apart (no rigid transform follows its tissue); a wrong transform leaves them all moving. Either way the
// pair's rigid result is not what it looks like, so a large misfit flags the pair (RegionalParams::flagMisfitPx on the
// median block, flagDeformationPx on the second largest). Measured on the benchmarks in docs/benchmark.md ("Flagging
// the pairs still apart after registration").
#include <limits>

#include "core/common/Transform.h"
#include "core/register/RoiFeatures.h"

namespace wsi {

struct LocalMisfit {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  double centrePx = kUnknown;  // level-0 px: residual shift of the block around the box centre
  double medianPx = kUnknown;  // level-0 px: the median over the blocks measured (a wrong transform moves them all)
  double maxPx = kUnknown;     // level-0 px: the largest residual shift of the blocks measured
  double secondPx = kUnknown;  // level-0 px: the second largest (one block can be fooled; two rarely are)
  int blocks = 0;              // blocks with tissue in both images and a clear correlation peak
  double levelDs = 1;          // level-0 px per px of the level measured
  bool known() const { return blocks > 0; }
};

// `fixed` and `moving`: one level's ROI images of a pair (grey stain image and tissue mask);
// `estimate` maps moving px to fixed px at that level, whose px are `ds` level-0 px.
// `minResponse`: the correlation peak (−1…1) below which a block's shift is not trusted. A shift
// is measured up to about 16 px at the analysed size (blocks of at most 192 px): more reads as that.
LocalMisfit measureLocalMisfit(const RoiImage& fixed, const RoiImage& moving, const Transform& estimate, double ds,
                               double minResponse);

}  // namespace wsi
