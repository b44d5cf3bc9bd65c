#pragma once
// Which region of a thresholded tissue score is the lumen (core/lumen/LumenSegmenter.h): each
// connected component is taken with its own holes filled (what a pale rim encloses — plasma, red
// cells — is lumen; the wall ring enclosed by tissue is not), then the one that overlaps the
// neighbour's lumen most, else the innermost one enclosing the seed, else the nearest to the seed.
// With a prior, a seed region that has grown past priorAreaRatio² x the prior's area gives way
// to the nearest region of the prior's size within maxSeedDistance ("moved": a tilted vessel's
// lumen a radius or more away from its neighbour's, the seed on the tissue it left); this comes
// before the leak rule below.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace wsi {

struct RegionRules {
  cv::Point2d seed;
  cv::Mat prior;                    // the neighbour's lumen (CV_8UC1, same size) or empty
  double priorArea = 0;             // its pixel count (0 = no prior)
  double minArea = 0, maxArea = 0;  // px, of the filled region
  double maxSeedDistance = 0;       // px, for a region that does not enclose the seed
  double minOverlap = 0.1;          // IoU with the prior to follow it
  double priorAreaRatio = 2.0;      // a region within [1/r, r] x priorArea is of the prior's size
};

struct LumenRegion {
  cv::Mat mask;     // CV_8UC1, full size, holes filled
  std::string how;  // "overlap", "seed", "moved", "nearest"
};

// `region`: CV_8UC1, non-zero = below the threshold. Nothing when no component qualifies, or
// when (no "moved" region found) the innermost region enclosing the seed is larger than maxArea
// and the seed lies on it or in a hole of it that holds no other region (a leak: a region
// elsewhere is not what the seed points at). When that hole holds other regions (the seed on a
// wall the tissue encloses), the nearest of them.
std::optional<LumenRegion> chooseRegion(const cv::Mat& region, const RegionRules& rules);

}  // namespace wsi
