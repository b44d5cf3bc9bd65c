#pragma once
// Vessel suggestions scored against a generated stack's ground truth (`suggest --truth`, the
// suggestion benchmark and tests). A true lumen of the section is found when a suggestion's centre
// lies within it, or its centre within the suggestion's lumen (the larger of the two radii: the
// generator's branches share their parent's lumen near the branch point, so one suggestion may
// find two vessels); a suggestion is right when it finds some true lumen, whatever its radius.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/metrics/GroundTruth.h"
#include "core/vessel/VesselSuggest.h"

namespace wsi {

struct TrueLumen {
  std::string id;
  cv::Point2d centre;   // level-0 px, the mask's centroid
  double radiusPx = 0;  // area-equivalent
  double contentFraction = 0;
  int foundBy = 0;  // 1-based rank of the best suggestion that finds it; 0: missed
};

struct SuggestTruthScore {
  int section = 0;
  double minRadiusPx = 0;                           // lumens at least this large are sought (recall)
  std::vector<TrueLumen> lumens;                    // every true lumen of the section with a mask
  std::vector<bool> right;                          // per suggestion
  int sought = 0, found = 0;                        // lumens with radius >= minRadiusPx, of them found
  int soughtWithContent = 0, foundWithContent = 0;  // those whose content fraction >= 0.5
  int rightCount = 0;
};

// The lumens come from the section's masks (IoError naming a mask that cannot be read).
SuggestTruthScore scoreSuggestions(const SuggestResult& r, const GroundTruth& truth, int section, double minRadiusPx);

// The section whose slide is `slidePath` (same file), or -1.
int truthSectionOf(const GroundTruth& truth, const std::string& slidePath);

Json suggestTruthToJson(const SuggestTruthScore& s);

}  // namespace wsi
