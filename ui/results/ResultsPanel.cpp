#include "ui/results/ResultsPanel.h"

#include <algorithm>
#include <cmath>

#include <QChart>
#include <QCategoryAxis>
#include <QChartView>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include "core/metrics/Dice.h"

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

QColor roiColour(size_t r) {
  static const QColor colours[] = {QColor(0xd6, 0x27, 0x28), QColor(0x1f, 0x77, 0xb4), QColor(0x2c, 0xa0, 0x2c),
                                   QColor(0xff, 0x7f, 0x0e), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b)};
  return colours[r % std::size(colours)];
}

QTableWidgetItem* item(const QString& text, bool bad = false) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(it->flags() & ~Qt::ItemIsEditable);
  if (bad) it->setForeground(QColor(0xb0, 0x00, 0x00));
  return it;
}

}  // namespace

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent), m_time(new QLabel), m_stats(new QLabel), m_chart(new QChart), m_table(new QTableWidget) {
  m_chartView = new QChartView(m_chart);
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumHeight(220);
  m_chart->setTitle(tr("Dice per consecutive pair"));
  m_chart->legend()->setAlignment(Qt::AlignBottom);
  m_time->setObjectName(QStringLiteral("time"));
  m_stats->setObjectName(QStringLiteral("stats"));
  m_stats->setWordWrap(true);
  m_table->setColumnCount(ColumnCount);
  m_table->setHorizontalHeaderLabels({tr("Pair"), tr("ROI"), tr("Status"), tr("Whole tissue"), tr("Angle (°)"),
                                      tr("Regional"), tr("Matches per level"), tr("Fine"), tr("Flags")});
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_time);
  layout->addWidget(m_chartView, 2);
  layout->addWidget(m_stats);
  layout->addWidget(m_table, 1);
  clear();
}

QString ResultsPanel::summaryText() const { return m_time->text() + QLatin1Char('\n') + m_stats->text(); }

void ResultsPanel::clear() {
  m_result.reset();
  m_chart->removeAllSeries();
  for (QAbstractAxis* a : m_chart->axes()) {
    m_chart->removeAxis(a);
    delete a;
  }
  m_table->setRowCount(0);
  m_time->setText(tr("No registration yet."));
  m_stats->clear();
}

void ResultsPanel::setResult(std::shared_ptr<const StackRegistration> result,
                             const std::vector<std::vector<double>>& dicePerRoi) {
  clear();
  m_result = std::move(result);
  if (!m_result) return;
  fillChart(dicePerRoi);
  fillTable();
  fillSummary(dicePerRoi);
}

QStringList ResultsPanel::flags(const PairReport& pair, size_t roi) {
  // Per ROI: the pair's own status is the worst over all ROIs, so it is not used here.
  bool few = false, fallback = pair.whole.status == StageStatus::Fallback;
  if (roi < pair.regional.size()) {
    fallback = fallback || pair.regional[roi].status == StageStatus::Fallback;
    for (const auto& l : pair.regional[roi].levels) few = few || (l.status == StageStatus::Fallback && l.proposals == 0);
  }
  if (roi < pair.fine.size()) fallback = fallback || pair.fine[roi].status == StageStatus::Fallback;
  QStringList out;
  if (pair.status == StageStatus::Failed) out << tr("failed");
  if (few) out << tr("few matches");
  if (fallback) out << tr("fallback");
  return out;
}

void ResultsPanel::fillChart(const std::vector<std::vector<double>>& dice) {
  const size_t pairs = m_result->files.size() > 1 ? m_result->files.size() - 1 : 0;
  auto* x = new QCategoryAxis;
  x->setTitleText(tr("consecutive pair (slices)"));
  x->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  for (size_t k = 0; k < pairs; ++k) x->append(tr("%1–%2").arg(k + 1).arg(k + 2), double(k + 1));
  x->setRange(0.5, double(pairs) + 0.5);
  double lowest = 1;
  for (const auto& d : dice)
    for (double v : d)
      if (std::isfinite(v)) lowest = std::min(lowest, v);
  auto* y = new QValueAxis;
  y->setTitleText(tr("Dice"));
  y->setRange(std::max(0.0, std::floor(lowest * 10 - 1) / 10), 1.0);
  y->setLabelFormat(QStringLiteral("%.2f"));
  m_chart->addAxis(x, Qt::AlignBottom);
  m_chart->addAxis(y, Qt::AlignLeft);
  for (size_t r = 0; r < dice.size() && r < m_result->rois.size(); ++r) {
    auto* line = new QLineSeries;
    line->setName(QString::fromStdString(m_result->rois[r].name));
    line->setPen(QPen(roiColour(r), 2));
    line->setPointsVisible(true);
    line->setMarkerSize(8);
    for (size_t k = 0; k < dice[r].size(); ++k)
      if (std::isfinite(dice[r][k])) line->append(double(k + 1), dice[r][k]);
    m_chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  m_chart->setTitle(dice.empty() ? tr("Dice per consecutive pair (no lumen masks known)")
                                 : tr("Dice per consecutive pair"));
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
      m_table->setItem(row, Pair, item(tr("%1 → %2").arg(p.moving + 1).arg(p.fixed + 1)));
      m_table->setItem(row, Roi, item(r < reg.rois.size() ? QString::fromStdString(reg.rois[r].name) : QString()));
      m_table->setItem(row, Status, item(status(p.status), p.status != StageStatus::Ok));
      m_table->setItem(row, Whole, item(status(p.whole.status), p.whole.status != StageStatus::Ok));
      m_table->setItem(row, Angle, item(QString::number(p.whole.angleDeg, 'f', 1)));
      QString matches;
      if (r < p.regional.size()) {
        m_table->setItem(row, Regional, item(status(p.regional[r].status), p.regional[r].status != StageStatus::Ok));
        for (const auto& l : p.regional[r].levels)
          matches += (matches.isEmpty() ? QString() : QStringLiteral(" | ")) + QString::number(l.matches);
      } else {
        m_table->setItem(row, Regional, item(status(StageStatus::Skipped)));
      }
      m_table->setItem(row, Matches, item(matches));
      m_table->setItem(row, Fine, item(r < p.fine.size() ? status(p.fine[r].status) : status(StageStatus::Skipped)));
      m_table->setItem(row, Flags, item(fl.join(QStringLiteral(", ")), !fl.isEmpty()));
      if (!p.message.empty()) m_table->item(row, Status)->setToolTip(QString::fromStdString(p.message));
    }
  }
}

void ResultsPanel::fillSummary(const std::vector<std::vector<double>>& dice) {
  const StackRegistration& reg = *m_result;
  m_time->setText(tr("%n slices registered onto slice %1 in %2 s", nullptr, static_cast<int>(reg.files.size()))
                      .arg(reg.reference + 1)
                      .arg(reg.seconds, 0, 'f', 1));
  QStringList lines;
  for (size_t r = 0; r < dice.size() && r < reg.rois.size(); ++r) {
    const MeanStd ms = meanStd(dice[r]);
    lines << tr("%1: Dice %2 ± %3 (%n pairs)", nullptr, ms.count)
                 .arg(QString::fromStdString(reg.rois[r].name))
                 .arg(ms.mean, 0, 'f', 3)
                 .arg(ms.std, 0, 'f', 3);
  }
  if (lines.isEmpty()) lines << tr("Dice: no lumen masks known for this stack.");
  m_stats->setText(lines.join(QLatin1Char('\n')));
}

}  // namespace wsi::ui
