#include "ui/common/PairFlags.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "core/metrics/Dice.h"
#include "ui/session/DiceSeries.h"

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
    else if (l.issue == LevelIssue::Inconsistent)
      out.push_back({PairFlagKind::Inconsistent, Text::tr("inconsistent with the skip pairs: %1").arg(q(l.message))});
    else if (l.issue == LevelIssue::Misaligned || l.issue == LevelIssue::Deformed)  // the kind names it
      out.push_back({l.issue == LevelIssue::Misaligned ? PairFlagKind::Misaligned : PairFlagKind::Deformed,
                     Text::tr("box check: %1").arg(q(l.message))});
    else if (l.issue == LevelIssue::TissueMoves)  // shown as deformed: the tissue does not move rigidly
      out.push_back({PairFlagKind::Deformed, Text::tr("tissue check: %1").arg(q(l.message))});
    else if (l.status == StageStatus::Fallback && l.level < 0)  // a note on the whole pair, not a level
      out.push_back({PairFlagKind::Fallback, Text::tr("regional: %1").arg(q(l.message))});
    else if (l.status == StageStatus::Fallback)
      out.push_back({PairFlagKind::Fallback,
                     Text::tr("regional level %1 kept the incoming estimate: %2").arg(l.level).arg(q(l.message))});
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
    out.push_back({PairFlagKind::LowConfidence,
                   Text::tr("low whole-tissue confidence (%1)").arg(pair.whole.confidence, 0, 'f', 3)});
  if (pair.whole.status == StageStatus::Failed || pair.whole.status == StageStatus::Fallback)
    out.push_back({PairFlagKind::Fallback, Text::tr("whole-tissue fallback: %1").arg(q(pair.whole.message))});
  else if (pair.status == StageStatus::Fallback && !pair.lowWholeConfidence && !pair.message.empty())
    out.push_back({PairFlagKind::Fallback, Text::tr("fallback: %1").arg(q(pair.message))});
  const size_t r = static_cast<size_t>(roi);
  if (roi >= 0 && r < pair.regional.size()) regionalFlags(pair.regional[r], out);
  if (roi >= 0 && r < pair.fine.size() &&
      (pair.fine[r].status == StageStatus::Fallback || pair.fine[r].status == StageStatus::Failed))
    out.push_back(
        {PairFlagKind::Fallback, Text::tr("fine stage kept the regional result: %1").arg(q(pair.fine[r].message))});
  return out;
}

QString flagKindName(PairFlagKind kind) {
  switch (kind) {
    case PairFlagKind::Failed: return Text::tr("failed");
    case PairFlagKind::Fallback: return Text::tr("fallback");
    case PairFlagKind::LowConfidence: return Text::tr("low confidence");
    case PairFlagKind::FewMatches: return Text::tr("few matches");
    case PairFlagKind::DiceDrop: return Text::tr("Dice drop");
    case PairFlagKind::Inconsistent: return Text::tr("inconsistent");
    case PairFlagKind::Misaligned: return Text::tr("misaligned");
    case PairFlagKind::Deformed: return Text::tr("deformed");
  }
  return {};
}

std::vector<PairFlag> diceFlags(const std::vector<DiceSeries>& series, const std::string& roi, int k) {
  std::vector<PairFlag> out;
  const QLocale locale;
  for (const DiceSeries& s : series) {
    if (s.roi != roi || std::find(s.drops.begin(), s.drops.end(), k) == s.drops.end()) continue;
    out.push_back({PairFlagKind::DiceDrop,
                   Text::tr("Dice %1, median %2 (%3)")
                       .arg(locale.toString(s.values[size_t(k)], 'f', 2), locale.toString(median(s.values), 'f', 2),
                            diceSourceLabel(s.source, s.edited))});
  }
  return out;
}

QString agreementText(const RegionalResult& regional) {
  QStringList parts;
  const QLocale locale;
  for (const LevelResult& l : regional.levels) {
    if (l.level < 0) continue;  // a note on the whole pair (pair shift, inconsistency), not a level
    if (l.chosen < 0) parts << Text::tr("kept");
    else parts << Text::tr("%1 %").arg(locale.toString(qRound(100 * l.agreement)));
  }
  return parts.join(QStringLiteral(" | "));
}

QString levelDetails(const RegionalResult& regional, const TissueCheck* check) {
  QStringList lines;
  for (const LevelResult& l : regional.levels)
    if (l.level >= 0)
      lines << Text::tr("level %1: %2 matches of %3 / %4 key points, %5 proposals, %6 % agree")
                   .arg(l.level)
                   .arg(l.matches)
                   .arg(l.keypointsFixed)
                   .arg(l.keypointsMoving)
                   .arg(l.proposals)
                   .arg(qRound(100 * l.agreement));
  if (regional.context0.area() > 0)
    lines << Text::tr("registered on %1 × %2 px around the box")
                 .arg(regional.context0.width)
                 .arg(regional.context0.height);
  const LocalMisfit& m = regional.misfit;
  if (m.known()) {
    const QLocale locale;
    lines << Text::tr("still apart after registration: %1 px (median of %n block(s)), %2 px at most", "", m.blocks)
                 .arg(locale.toString(m.medianPx, 'f', 1), locale.toString(m.maxPx, 'f', 1));
  }
  if (check && check->status == StageStatus::Ok)
    lines << Text::tr("tissue check: an affine fit moves the box's central half %1 px from this result")
                 .arg(QLocale().toString(check->shiftPx, 'f', 1));
  else if (check && check->status == StageStatus::Fallback)
    lines << Text::tr("tissue check: %1").arg(q(check->message));
  return lines.join(QLatin1Char('\n'));
}

}  // namespace wsi::ui
