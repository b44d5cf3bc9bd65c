#pragma once
// The similarity index from registered lumen masks: Dice of each consecutive pair of sections,
// mean ± std per ROI (core/metrics/Dice.h), and a small CSV/JSON writer for reports and exports.
#include <string>
#include <vector>

#include "core/common/Json.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/metrics/Dice.h"

namespace wsi {

struct RoiDice {
  std::string roiName;
  std::vector<double> pairDice;  // [i] = Dice(section i, section i+1); NaN when either has no mask or both are empty
  MeanStd stats;                 // over the finite values
};

RoiDice consecutiveDice(const RegisteredMasks& masks);

// "roi,pair,section_a,section_b,dice" (1-based sections, empty dice = undefined), then one
// "roi,mean,,,<mean>" and "roi,std,,,<std>" line per ROI.
std::string diceToCsv(const std::vector<RoiDice>& rois);
// {"format":"wsistack-dice","rois":[{"roi","pairs":[{"a","b","dice"|null}],"mean","std","count"}]}
Json diceToJson(const std::vector<RoiDice>& rois);
// DIR/dice.csv and DIR/dice.json, atomically; IoError naming the file.
void writeDice(const std::string& dir, const std::vector<RoiDice>& rois);

}  // namespace wsi
