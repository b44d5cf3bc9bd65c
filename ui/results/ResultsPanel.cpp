#include "ui/results/ResultsPanel.h"

#include <algorithm>
#include <cmath>

#include <QChart>
#include <QChartView>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QTextDocument>
#include <QVBoxLayout>

#include "core/metrics/Dice.h"
#include "ui/common/PairFlags.h"
#include "ui/results/DiceChart.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/DiceSeries.h"
#include "ui/session/Session.h"

namespace wsi::ui {
namespace {

QString status(StageStatus s) {
  switch (s) {
    case StageStatus::Ok: return ResultsPanel::tr("ok");
    case StageStatus::Fallback: return ResultsPanel::tr("fallback");
    case StageStatus::Failed: return ResultsPanel::tr("failed");
    case StageStatus::Skipped: return ResultsPanel::tr("skipped");
  }
  return {};
}

QTableWidgetItem* item(const QString& text, bool bad = false) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(it->flags() & ~Qt::ItemIsEditable);
  if (bad) it->setForeground(QColor(0xb0, 0x00, 0x00));
  return it;
}

}  // namespace

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent), m_stale(new QLabel), m_time(new QLabel), m_stats(new QLabel), m_chart(new QChart),
      m_table(new QTableWidget) {
  m_chartView = new QChartView(m_chart);
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumHeight(220);
  m_chart->setTitle(tr("Dice per consecutive pair"));
  m_chart->legend()->hide();  // the summary names the series in their colours
  m_stale->setObjectName(QStringLiteral("stale"));
  m_stale->setWordWrap(true);
  m_stale->setStyleSheet(
      QStringLiteral("background: #fff3c4; color: #6b4e00; padding: 6px; border: 1px solid #e0c060"));
  m_time->setObjectName(QStringLiteral("time"));
  m_stats->setObjectName(QStringLiteral("stats"));
  m_stats->setWordWrap(true);
  m_stats->setTextFormat(Qt::RichText);
  m_table->setColumnCount(ColumnCount);
  m_table->setHorizontalHeaderLabels({tr("Pair"), tr("ROI"), tr("Status"), tr("Whole tissue"), tr("Angle (°)"),
                                      tr("Regional"), tr("Agreement per level"), tr("Fine"), tr("Stack residual (px)"),
                                      tr("Dice"), tr("Flags")});
  m_table->horizontalHeaderItem(Residual)->setToolTip(
      tr("How far the pair lies from the placement solved over every pair and the skip pairs "
         "(Register ▸ Parameters ▸ Stack ▸ Skip pairs); empty when that is off."));
  m_table->horizontalHeaderItem(Agreement)->setToolTip(
      tr("Share of the key-point proposals that agree with the chosen transform, coarse to fine "
         "(kept: the level kept the incoming estimate). Hover a cell for the matches per level."));
  m_table->verticalHeader()->hide();
  // Interactive columns: the table never asks the dock for more width than it has.
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustIgnored);
  for (QLabel* l : {m_stale, m_time, m_stats}) l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_stale);
  layout->addWidget(m_time);
  layout->addWidget(m_chartView, 2);
  layout->addWidget(m_stats);
  layout->addWidget(m_table, 1);
  clear();
}

void ResultsPanel::setSession(Session* session) {
  m_session = session;
  if (!m_session) return;
  for (auto signal : {&Session::resultChanged, &Session::diceChanged, &Session::staleChanged, &Session::roisChanged})
    connect(m_session, signal, this, &ResultsPanel::fromSession);
  fromSession();
}

void ResultsPanel::fromSession() { showResult(m_session->result(), m_session->dice(), m_session->staleText()); }

QString ResultsPanel::summaryText() const {
  QTextDocument plain;  // the series lines without their colour marks
  plain.setHtml(m_stats->text());
  const QString lines = plain.toPlainText().replace(QChar::LineSeparator, QLatin1Char('\n'));
  return m_time->text() + QLatin1Char('\n') + QString(lines).replace(QStringLiteral("■ "), QString());
}
QString ResultsPanel::staleText() const { return m_stale->isHidden() ? QString() : m_stale->text(); }

void ResultsPanel::clear() {
  m_result.reset();
  m_dice.clear();
  clearChart(*m_chart);
  m_table->setRowCount(0);
  m_stale->hide();
  m_time->setText(tr("No registration yet."));
  m_stats->clear();
}

void ResultsPanel::setResult(std::shared_ptr<const StackRegistration> result,
                             const std::vector<std::vector<double>>& dicePerRoi) {
  const std::vector<RoiSpec> rois = result ? result->rois : std::vector<RoiSpec>{};
  showResult(std::move(result), diceSeries({}, dicePerRoi, rois));
}

void ResultsPanel::showResult(std::shared_ptr<const StackRegistration> result, std::vector<DiceSeries> dice,
                              const QString& staleText) {
  clear();
  m_result = std::move(result);
  if (!m_result) return;
  m_dice = std::move(dice);
  m_stale->setText(staleText);
  m_stale->setVisible(!staleText.isEmpty());
  const size_t pairs = m_result->files.size() > 1 ? m_result->files.size() - 1 : 0;
  fillDiceChart(*m_chart, pairs, m_dice, [this](const std::string& roi, size_t i) { return colourOf(roi, i); });
  fillTable();
  fillSummary();
}

QColor ResultsPanel::colourOf(const std::string& roi, size_t index) const {
  size_t position = index;  // the ROI's place in the result, so that both series of an ROI match
  for (size_t r = 0; m_result && r < m_result->rois.size(); ++r)
    if (m_result->rois[r].name == roi) position = r;
  return m_session ? m_session->roiModel()->colourOf(roi, position) : RoiModel::paletteColour(position);
}

QStringList ResultsPanel::flags(const PairReport& pair, size_t roi) const {
  std::vector<PairFlag> all = pairFlags(pair, static_cast<int>(roi));
  if (m_result && roi < m_result->rois.size()) {
    const auto dice = diceFlags(m_dice, m_result->rois[roi].name, std::min(pair.fixed, pair.moving));
    all.insert(all.end(), dice.begin(), dice.end());
  }
  QStringList out;
  for (const PairFlag& f : all)
    if (!out.contains(flagKindName(f.kind))) out << flagKindName(f.kind);
  return out;
}

QString ResultsPanel::residualText(const PairReport& pair, size_t roi) const {
  if (roi >= pair.stack.size()) return {};
  return QLocale().toString(pair.stack[roi].residualPx, 'f', 1);
}

QString ResultsPanel::diceText(const std::string& roi, int pair) const {
  QStringList values;  // the masks' series first, then the generator truth
  for (const DiceSeries& s : m_dice)
    if (s.roi == roi && pair < int(s.values.size()) && std::isfinite(s.values[size_t(pair)]))
      values << QLocale().toString(s.values[size_t(pair)], 'f', 3);
  return values.join(QStringLiteral(" / "));
}

void ResultsPanel::fillTable() {
  const StackRegistration& reg = *m_result;
  const size_t perPair = std::max<size_t>(1, reg.rois.size());
  m_table->setRowCount(int(reg.pairs.size() * perPair));
  std::vector<const PairReport*> ordered;  // stack order, not processing order
  for (const PairReport& p : reg.pairs) ordered.push_back(&p);
  std::stable_sort(ordered.begin(), ordered.end(), [](auto* a, auto* b) { return a->moving < b->moving; });
  int row = 0;
  for (const PairReport* pp : ordered) {
    const PairReport& p = *pp;
    for (size_t r = 0; r < perPair; ++r, ++row) {
      const QStringList fl = flags(p, r);
      const std::string roi = r < reg.rois.size() ? reg.rois[r].name : std::string();
      m_table->setItem(row, Pair, item(tr("%1 → %2").arg(p.moving + 1).arg(p.fixed + 1)));
      m_table->setItem(row, Roi, item(QString::fromStdString(roi)));
      m_table->setItem(row, Status, item(status(p.status), p.status != StageStatus::Ok));
      m_table->setItem(row, Whole, item(status(p.whole.status), p.whole.status != StageStatus::Ok));
      m_table->setItem(row, Angle, item(QLocale().toString(p.whole.angleDeg, 'f', 1)));
      if (r < p.regional.size()) {
        m_table->setItem(row, Regional, item(status(p.regional[r].status), p.regional[r].status != StageStatus::Ok));
        m_table->setItem(row, Agreement, item(agreementText(p.regional[r])));
        m_table->item(row, Agreement)
            ->setToolTip(levelDetails(p.regional[r], r < p.tissue.size() ? &p.tissue[r] : nullptr));
      } else {
        m_table->setItem(row, Regional, item(status(StageStatus::Skipped)));
        m_table->setItem(row, Agreement, item(QString()));
      }
      m_table->setItem(row, Fine, item(r < p.fine.size() ? status(p.fine[r].status) : status(StageStatus::Skipped)));
      m_table->setItem(row, Residual, item(residualText(p, r)));
      if (r < p.stack.size() && p.stack[r].skipFixed >= 0)
        m_table->item(row, Residual)
            ->setToolTip(tr("Skip pair onto slice %1: %2 px from the solution")
                             .arg(p.stack[r].skipFixed + 1)
                             .arg(QLocale().toString(p.stack[r].skipResidualPx, 'f', 1)));
      m_table->setItem(row, Dice, item(diceText(roi, std::min(p.fixed, p.moving))));
      m_table->setItem(row, Flags, item(fl.join(QStringLiteral(", ")), !fl.isEmpty()));
      QStringList details;
      for (const PairFlag& f : pairFlags(p, int(r))) details << f.text;
      for (const PairFlag& f : diceFlags(m_dice, roi, std::min(p.fixed, p.moving))) details << f.text;
      m_table->item(row, Flags)->setToolTip(details.join(QLatin1Char('\n')));
      if (!p.message.empty()) m_table->item(row, Status)->setToolTip(QString::fromStdString(p.message));
    }
  }
  m_table->resizeColumnsToContents();
}

void ResultsPanel::fillSummary() {
  const StackRegistration& reg = *m_result;
  const QLocale locale;
  m_time->setText(tr("%n slices registered onto slice %1 in %2 s", nullptr, static_cast<int>(reg.files.size()))
                      .arg(reg.reference + 1)
                      .arg(locale.toString(reg.seconds, 'f', 1)));
  QStringList lines;
  for (size_t i = 0; i < m_dice.size(); ++i) {
    const DiceSeries& s = m_dice[i];
    const MeanStd ms = meanStd(s.values);
    QString line = tr("%1: Dice %2 ± %3 (%n pairs)", nullptr, ms.count)
                       .arg(seriesName(s))
                       .arg(locale.toString(ms.mean, 'f', 3))
                       .arg(locale.toString(ms.std, 'f', 3));
    if (!s.drops.empty()) {
      QStringList pairs;
      for (int k : s.drops) pairs << tr("%1–%2").arg(k + 1).arg(k + 2);
      line += QLatin1Char(' ') +
              tr("— Dice drop at pair %1", nullptr, int(s.drops.size())).arg(pairs.join(QStringLiteral(", ")));
    }
    const QString mark = QStringLiteral("<span style=\"color:%1\">■</span> ").arg(colourOf(s.roi, i).name());
    lines << mark + line.toHtmlEscaped();
  }
  if (lines.isEmpty())
    lines << tr("Dice: no lumen masks yet — segment them (3D vessel ▸ Segment lumen) or import them (File ▸ Import "
                "Lumen Masks…).")
                 .toHtmlEscaped();
  m_stats->setText(lines.join(QStringLiteral("<br>")));
}

}  // namespace wsi::ui
