#pragma once
// The Dice series the session shows: one per ROI from its lumen masks (consecutive sections, core's
// consecutiveDice), then one per ROI from the generator's true masks when the result has them, and
// which pairs of a series drop well below its median. Plain functions, no state.
#include <QString>
#include <vector>

#include "ui/session/SessionTypes.h"

namespace wsi::ui {

// A pair is a drop when its Dice is below median − max(kDropMargin, 3 × MAD) of its series (MAD:
// the median absolute deviation): a fold or a tear through the lumen, not the usual scatter.
constexpr double kDiceDropMargin = 0.1;

std::vector<DiceSeries> diceSeries(const std::vector<LumenEntry>& lumen,
                                   const std::vector<std::vector<double>>& truthDice,
                                   const std::vector<RoiSpec>& resultRois);
// The pairs of `values` (finite ones only) well below their median; empty with fewer than 3 values.
std::vector<int> diceDrops(const std::vector<double>& values);

// "segmented", "segmented, edited", "imported", "drawn", "generator truth" (translated).
QString diceSourceLabel(DiceSource source, bool edited);
DiceSource diceSourceOf(MaskOrigin origin);

}  // namespace wsi::ui
