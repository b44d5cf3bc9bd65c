#include "ui/check/PairFlags.h"

#include <QCoreApplication>

namespace wsi::ui {
namespace {

// lupdate reads Text::tr() with the context below.
struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::PairFlags)
};
QString q(const std::string& s) { return QString::fromStdString(s); }

void regionalFlags(const RegionalResult& r, std::vector<PairFlag>& out) {
  for (const LevelResult& l : r.levels) {
    if (l.issue == LevelIssue::FewMatches)
      out.push_back({PairFlagKind::FewMatches, Text::tr("few matches at level %1: %2").arg(l.level).arg(l.matches)});
    else if (l.status == StageStatus::Fallback)
      out.push_back({PairFlagKind::Fallback, Text::tr("regional level %1 kept the incoming estimate: %2").arg(l.level).arg(q(l.message))});
  }
  if (r.status == StageStatus::Failed) out.push_back({PairFlagKind::Failed, Text::tr("regional stage failed")});
}

}  // namespace

const PairReport* findPair(const StackRegistration& reg, int a, int b) {
  for (const PairReport& p : reg.pairs)
    if ((p.fixed == a && p.moving == b) || (p.fixed == b && p.moving == a)) return &p;
  return nullptr;
}

std::vector<PairFlag> pairFlags(const PairReport& pair, int roi) {
  std::vector<PairFlag> out;
  if (pair.status == StageStatus::Failed) {
    out.push_back({PairFlagKind::Failed, Text::tr("failed: %1").arg(q(pair.message))});
    return out;
  }
  if (pair.lowWholeConfidence)
    out.push_back({PairFlagKind::LowConfidence, Text::tr("low whole-tissue confidence (%1)").arg(pair.whole.confidence, 0, 'f', 3)});
  if (pair.whole.status == StageStatus::Failed || pair.whole.status == StageStatus::Fallback)
    out.push_back({PairFlagKind::Fallback, Text::tr("whole-tissue fallback: %1").arg(q(pair.whole.message))});
  else if (pair.status == StageStatus::Fallback && !pair.lowWholeConfidence && !pair.message.empty())
    out.push_back({PairFlagKind::Fallback, Text::tr("fallback: %1").arg(q(pair.message))});
  const size_t r = static_cast<size_t>(roi);
  if (roi >= 0 && r < pair.regional.size()) regionalFlags(pair.regional[r], out);
  if (roi >= 0 && r < pair.fine.size() &&
      (pair.fine[r].status == StageStatus::Fallback || pair.fine[r].status == StageStatus::Failed))
    out.push_back({PairFlagKind::Fallback, Text::tr("fine stage kept the regional result: %1").arg(q(pair.fine[r].message))});
  return out;
}

QString flagKindName(PairFlagKind kind) {
  switch (kind) {
    case PairFlagKind::Failed: return Text::tr("failed");
    case PairFlagKind::Fallback: return Text::tr("fallback");
    case PairFlagKind::LowConfidence: return Text::tr("low confidence");
    case PairFlagKind::FewMatches: return Text::tr("few matches");
  }
  return {};
}

}  // namespace wsi::ui
