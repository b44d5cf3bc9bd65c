#pragma once
// What the lumen segmentation says about each section besides its mask: how the region was
// found, its shape, and the flags that mark a mask which leaks or is implausible (so it is not
// silently kept). Written by `wsistack-cli lumen` (stdout, masks.json) and shown by the GUI.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/lumen/LumenShape.h"

namespace wsi {

enum class LumenStatus { Ok, Flagged, None, Unreadable };
template <>
struct EnumNames<LumenStatus> {
  static constexpr std::pair<LumenStatus, std::string_view> names[] = {{LumenStatus::Ok, "ok"},
                                                                       {LumenStatus::Flagged, "flagged"},
                                                                       {LumenStatus::None, "none"},
                                                                       {LumenStatus::Unreadable, "unreadable"}};
};

struct LumenSectionReport {
  LumenStatus status = LumenStatus::None;
  std::string how;       // "seed", "overlap" (the neighbour's lumen), "moved", "nearest"; for None the reason
  double threshold = 0;  // tissue score threshold of the chosen region (optical density units)
  double contrast = 0;   // mean tissue score just outside the region minus inside
  MaskShape shape;
  std::vector<std::string> flags;  // why a section is Flagged, e.g. "area 3.10 x its neighbours'"
  std::string text() const;        // one line: "ok (seed), area 4566 px, solidity 0.93, …"
  Json toJson() const;
};

struct FlagLimits {
  double maxAreaRatio = 2;          // area outside [1/r, r] × the median area of the section and its
                                    // neighbours (up to two with a mask on each side; with a single
                                    // neighbour, that neighbour's area)
  double maxBorderFraction = 0.15;  // outline on the ROI border
  double minSolidity = 0.7;
  double maxContrastDrop = 3;       // a weak wall: contrast below 1/this × the neighbours'…
  double weakWallAreaRatio = 1.15;  // …flagged with an area outside [1/r, r] × the neighbours'
};

// Shape flags of one section (border, solidity); does not touch sections without a mask.
void flagShape(LumenSectionReport& r, const FlagLimits& limits);
// Shape flags for every section (recomputed from scratch), then the area of each section against
// its neighbours' (FlagLimits::maxAreaRatio; weakWallAreaRatio for a section whose contrast is far
// below its neighbours'). Sets status Flagged where a flag applies.
void flagSections(std::vector<LumenSectionReport>& sections, const FlagLimits& limits);

int flaggedCount(const std::vector<LumenSectionReport>& sections);

}  // namespace wsi
