#pragma once
// Per-pair warnings of a registration, for the alignment check: what the engine flagged (failed
// slices, fallbacks, low whole-tissue confidence, too few matches) for one consecutive pair.
#include <QString>
#include <vector>

#include "core/register/StackRegistrar.h"

namespace wsi::ui {

enum class PairFlagKind { Failed, Fallback, LowConfidence, FewMatches };

struct PairFlag {
  PairFlagKind kind;
  QString text;  // translated, with the engine's message
};

// The report of the pair between sections a and b (either order), null when there is none.
const PairReport* findPair(const StackRegistration& reg, int a, int b);
// The flags of `pair` for ROI `roi` (-1: only the whole-tissue stage). Empty when all is fine.
std::vector<PairFlag> pairFlags(const PairReport& pair, int roi);
QString flagKindName(PairFlagKind kind);

}  // namespace wsi::ui
