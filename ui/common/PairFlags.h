#pragma once
// Per-pair warnings of a registration for the results table and the alignment check — the one
// place where the GUI reads the engine's per-pair and per-level quality fields: what the engine
// flagged (failed slices, fallbacks, low whole-tissue confidence, too few matches) for one
// consecutive pair, the per-level agreement shown instead of the capped match count, and the
// pairs whose lumen Dice drops well below the ROI's median.
#include <QString>
#include <vector>

#include "core/register/StackRegistrar.h"
#include "ui/session/SessionTypes.h"

namespace wsi::ui {

enum class PairFlagKind { Failed, Fallback, LowConfidence, FewMatches, DiceDrop, Inconsistent, Misaligned, Deformed };

struct PairFlag {
  PairFlagKind kind;
  QString text;  // translated, with the engine's message
};

// The report of the pair between sections a and b (either order), null when there is none.
const PairReport* findPair(const StackRegistration& reg, int a, int b);
// The flags of `pair` for ROI `roi` (-1: only the whole-tissue stage). Empty when all is fine.
std::vector<PairFlag> pairFlags(const PairReport& pair, int roi);
QString flagKindName(PairFlagKind kind);
// The Dice drops of ROI `roi` at the pair (k, k+1) in `series` (one per series that flags it).
std::vector<PairFlag> diceFlags(const std::vector<DiceSeries>& series, const std::string& roi, int k);

// Per level, coarse to fine: the share of the triple proposals that agree with the chosen one
// ("92 % | 85 % | kept"; "kept" = the incoming estimate was kept), and a tooltip with the matches
// (capped at RegionalParams::maxMatches) of how many key points, the box's residual misfit and,
// when `check` ran, what the tissue check measured.
QString agreementText(const RegionalResult& regional);
QString levelDetails(const RegionalResult& regional, const TissueCheck* check = nullptr);

}  // namespace wsi::ui
