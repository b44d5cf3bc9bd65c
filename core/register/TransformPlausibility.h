#pragma once
// What readers of stored registration results refuse (issue 16): a matrix that no registration of
// serial sections produces. transforms.json (and the copy a project file embeds) is checked matrix
// by matrix on read, so that export, lumen, mesh, the GUI and projects never work on it.
#include <string>

#include "core/common/Transform.h"

namespace wsi {

// Scale bounds: the singular values of the matrix's linear part (its 2x2 upper-left block).
inline constexpr double kMinPlausibleScale = 1e-3;
inline constexpr double kMaxPlausibleScale = 1e3;
// Translation bound in slide extents. transforms.json does not store the slides' sizes: the extent
// is the larger of the ROI boxes' far corner and kLargestSlidePx (2^18 px, beyond the level 0 of
// any whole-slide scanner we know of), so that only absurd shifts are refused.
inline constexpr double kMaxShiftInSlides = 100;
inline constexpr double kLargestSlidePx = 262144;

// Empty when `t` is plausible; otherwise the reason, e.g. "singular matrix (determinant 0)" or
// "scale 2e+05 outside [0.001, 1000]". `slideExtentPx`: see kMaxShiftInSlides.
std::string transformProblem(const Transform& t, double slideExtentPx);

}  // namespace wsi
