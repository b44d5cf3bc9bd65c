#pragma once
// Least-squares rigid (rotation + translation) or similarity fit between point sets, via Eigen's
// Umeyama; and the triples of matches that give the paper's C(8,3) = 56 proposals.
#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Transform.h"

namespace wsi {

// Transform mapping `from[i]` onto `to[i]` in the least-squares sense; nullopt when degenerate
// (fewer than 2 points, or all points (nearly) coincident/collinear for 3+ points).
std::optional<Transform> fitRigid(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                                  bool withScale = false);

// All index triples i < j < k of n items, in lexicographic order.
std::vector<std::array<int, 3>> allTriples(int n);

}  // namespace wsi
