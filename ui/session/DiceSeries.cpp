#include "ui/session/DiceSeries.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "core/lumen/LumenDice.h"
#include "core/metrics/Dice.h"  // median of the finite values

namespace wsi::ui {
namespace {

// lupdate reads Text::tr() with the context below.
struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::DiceSeries)
};

}  // namespace

std::vector<int> diceDrops(const std::vector<double>& values) {
  std::vector<int> out;
  const auto finite = std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  if (finite < 3) return out;
  const double m = median(values);
  std::vector<double> deviations;
  for (double v : values)
    if (std::isfinite(v)) deviations.push_back(std::abs(v - m));
  const double limit = m - std::max(kDiceDropMargin, 3 * median(deviations));
  for (size_t k = 0; k < values.size(); ++k)
    if (std::isfinite(values[k]) && values[k] < limit) out.push_back(int(k));
  return out;
}

DiceSource diceSourceOf(MaskOrigin origin) {
  switch (origin) {
    case MaskOrigin::Segmented: return DiceSource::Segmented;
    case MaskOrigin::Imported: return DiceSource::Imported;
    case MaskOrigin::Drawn: return DiceSource::Drawn;
  }
  return DiceSource::Segmented;
}

std::vector<DiceSeries> diceSeries(const std::vector<LumenEntry>& lumen,
                                   const std::vector<std::vector<double>>& truthDice,
                                   const std::vector<RoiSpec>& resultRois) {
  std::vector<DiceSeries> out;
  for (const LumenEntry& e : lumen) {
    DiceSeries s;
    s.roi = e.masks.roiName;
    s.source = diceSourceOf(e.origin);
    s.edited = e.edited;
    s.values = consecutiveDice(e.masks).pairDice;
    s.drops = diceDrops(s.values);
    out.push_back(std::move(s));
  }
  for (size_t r = 0; r < truthDice.size() && r < resultRois.size(); ++r) {
    DiceSeries s;
    s.roi = resultRois[r].name;
    s.source = DiceSource::Truth;
    s.values = truthDice[r];
    s.drops = diceDrops(s.values);
    out.push_back(std::move(s));
  }
  return out;
}

QString diceSourceLabel(DiceSource source, bool edited) {
  QString label;
  switch (source) {
    case DiceSource::Segmented: label = Text::tr("segmented"); break;
    case DiceSource::Imported: label = Text::tr("imported"); break;
    case DiceSource::Drawn: label = Text::tr("drawn"); break;
    case DiceSource::Truth: label = Text::tr("generator truth"); break;
  }
  return edited && source != DiceSource::Truth ? Text::tr("%1, edited").arg(label) : label;
}

}  // namespace wsi::ui
