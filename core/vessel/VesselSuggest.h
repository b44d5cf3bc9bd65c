#pragma once
// Vessel suggestion on a slide at low magnification: candidate lumens (LumenCandidates.h) ranked
// by how much they look like a cut vessel, as ROI boxes `register --roi` takes (level-0 px, best
// first). The analysis image is read so that the smallest radius sought spans a few pixels, no
// larger than a cap (then the smallest radius found grows, and the result says so).
//
// A pale candidate (LumenCandidates.h):
//   score = shape · depth · sqrt(max(smoothness, content)) · (0.5 + 0.5 · max(wall, content)) · (0.5 + 0.5 · size)
// an enclosed one (a region a denser wall encloses; a lumen full of plasma and red cells):
//   score = shape · wall · convexity · (0.5 + 0.5 · size)
// with each part in [0, 1]: shape from the hull's aspect (0.08 → 0, ≥ 0.3 → 1), depth from how
// glass-like the lumen is (0.55 → 0, 0.85 → 1), wall from the ring's density over the tissue's
// (1 → 0, 1.6 → 1), content from a compact core inside the lumen (0 → 0, 20 % of it → 1) times depth
// (the speckle of a nuclear stain in tissue is no lumen's content), smoothness from the outline's
// raggedness (1.45 → 0, 1.15 → 1), convexity from region / hull area (0.7 → 0, 0.9 → 1; reported as
// smoothness), size from the radius (the smallest sought → 0, ten times it → 1). Candidates whose
// centre lies within the lumen of a better one (or the better one's centre within theirs) are
// dropped (one vessel, one box).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/Json.h"
#include "core/common/Progress.h"
#include "core/io/SlideSource.h"

namespace wsi {

struct SuggestParams {
  double minRadiusUm = 0;          // smallest lumen radius sought, µm (0: use minRadiusPx)
  double minRadiusPx = 10;         // … in level-0 px, when minRadiusUm is 0 (or the slide has no µm/px)
  double maxRadiusFraction = 0.2;  // largest lumen radius, × the slide's shorter side
  int maxCount = 10;               // suggestions at most
  double minScore = 0.25;          // suggestions below are not returned (generated slides: tears 0.23..0.29)
  double pxPerMinRadius = 4;       // analysis px across the smallest radius…
  int maxAnalysisSide = 2048;      // …unless the analysis image would be longer than this
  double paleFraction = 0.4;       // pale: OD below glass + this × (tissue − glass)
  int enclosedLevels = 3;          // OD levels between the tissue's and the dense tail's at which regions a
                                   // wall encloses are sought (lumens full of content); 0: pale regions only
  double roiScale = 5.5;           // box side = this × the lumen's diameter (the generator's ROIs)…
  int minRoiSidePx = 256;          // …and at least this many level-0 px
  std::vector<std::string> validate() const;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SuggestParams, minRadiusUm, minRadiusPx, maxRadiusFraction, maxCount,
                                                minScore, pxPerMinRadius, maxAnalysisSide, paleFraction, enclosedLevels,
                                                roiScale, minRoiSidePx)

struct VesselSuggestion {
  std::string name;                                                              // "s1", "s2", … in rank order
  cv::Rect box0;                                                                 // level-0 px, clipped to the slide
  cv::Point2d centre0;                                                           // the lumen's centre, level-0 px
  double radiusPx = 0;                                                           // its equivalent radius, level-0 px
  double score = 0;                                                              // [0, 1]
  double shape = 0, depth = 0, wall = 0, content = 0, smoothness = 0, size = 0;  // the score's parts
  bool enclosed = false;  // found as a region a denser wall encloses, not as a pale one
  bool filled = false;    // enclosed, and most of its lumen is not pale: plasma, red cells
};

struct SuggestResult {
  std::vector<VesselSuggestion> suggestions;
  double downsample = 1;   // of the analysis image
  double minRadiusPx = 0;  // the smallest radius actually sought, level-0 px
  int candidates = 0;      // candidate regions measured (pale and enclosed)
  std::vector<std::string> notes;
};

// UsageError for invalid params or minRadiusUm on a slide without µm/px; IoError from reading; Cancelled.
SuggestResult suggestVessels(const SlideSource& slide, const SuggestParams& params, Progress& progress);
// The same on an RGB image of the slide at `downsample` (level-0 px per px); `size0` the level-0 size.
SuggestResult suggestVesselsInImage(const cv::Mat& rgb, double downsample, cv::Size size0, double minRadiusPx,
                                    const SuggestParams& params, Progress& progress);

Json suggestionsToJson(const SuggestResult& r);

}  // namespace wsi
