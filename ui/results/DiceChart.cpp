#include "ui/results/DiceChart.h"

#include <QCategoryAxis>
#include <QChart>
#include <QCoreApplication>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/session/DiceSeries.h"

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::ResultsPanel)
};

const QColor kDropColour(20, 20, 20);  // no ROI has black: a drop ring never looks like a series

QCategoryAxis* pairAxis(size_t pairs) {
  auto* x = new QCategoryAxis;
  x->setTitleText(Text::tr("consecutive pair (slices)"));
  x->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  for (size_t k = 0; k < pairs; ++k) x->append(Text::tr("%1–%2").arg(k + 1).arg(k + 2), double(k + 1));
  x->setRange(0.5, double(pairs) + 0.5);
  return x;
}

QValueAxis* diceAxis(const std::vector<DiceSeries>& series) {
  double lowest = 1;
  for (const DiceSeries& s : series)
    for (double v : s.values)
      if (std::isfinite(v)) lowest = std::min(lowest, v);
  auto* y = new QValueAxis;
  y->setTitleText(Text::tr("Dice"));
  y->setRange(std::max(0.0, std::floor(lowest * 10 - 1) / 10), 1.0);
  y->applyNiceNumbers();  // ticks at round values
  y->setMax(1.0);
  y->setLabelFormat(QStringLiteral("%.2f"));
  return y;
}

}  // namespace

QString seriesName(const DiceSeries& s) {
  return Text::tr("%1 (%2)").arg(QString::fromStdString(s.roi), diceSourceLabel(s.source, s.edited));
}

void clearChart(QChart& chart) {
  chart.removeAllSeries();
  for (QAbstractAxis* a : chart.axes()) {
    chart.removeAxis(a);
    delete a;
  }
}

void fillDiceChart(QChart& chart, size_t pairs, const std::vector<DiceSeries>& series, const RoiColour& colour) {
  clearChart(chart);
  auto* x = pairAxis(pairs);
  auto* y = diceAxis(series);
  chart.addAxis(x, Qt::AlignBottom);
  chart.addAxis(y, Qt::AlignLeft);
  auto* drops = new QScatterSeries;
  drops->setName(Text::tr("Dice drop"));
  drops->setColor(Qt::transparent);
  drops->setBorderColor(kDropColour);
  drops->setPen(QPen(kDropColour, 3));
  drops->setMarkerSize(16);
  for (size_t i = 0; i < series.size(); ++i) {
    const DiceSeries& s = series[i];
    auto* line = new QLineSeries;
    line->setName(seriesName(s));
    line->setPen(QPen(colour(s.roi, i), 2, s.source == DiceSource::Truth ? Qt::DashLine : Qt::SolidLine));
    line->setPointsVisible(s.source != DiceSource::Truth);  // the truth: a dashed line, no points
    line->setMarkerSize(7);
    for (size_t k = 0; k < s.values.size(); ++k)
      if (std::isfinite(s.values[k])) line->append(double(k + 1), s.values[k]);
    for (int k : s.drops) drops->append(double(k + 1), s.values[size_t(k)]);
    chart.addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  if (drops->count() > 0) {
    chart.addSeries(drops);
    drops->attachAxis(x);
    drops->attachAxis(y);
  } else {
    delete drops;
  }
  chart.setTitle(
      Text::tr("Dice per consecutive pair"));  // "no masks yet" is said below the chart (a long title is cut)
}

}  // namespace wsi::ui
