#include "ui/vessel3d/DiameterChart.h"

#include <QChart>
#include <QCoreApplication>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "ui/results/DiceChart.h"

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::VesselAnalysisPanel)
};

QValueAxis* axis(const QString& title, double max) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  a->setRange(0, std::max(1.0, max));
  a->applyNiceNumbers();
  a->setMin(0);
  a->setLabelFormat(QStringLiteral("%.0f"));
  return a;
}

// Three ticks (0, half, top) at a round top: a short chart in a narrow dock elides more labels.
QValueAxis* diameterAxis(const QString& title, double max) {
  auto* a = new QValueAxis;
  a->setTitleText(title);
  const double step = max > 100 ? 50 : max > 20 ? 10 : max > 4 ? 2 : 0.5;
  a->setRange(0, std::max(step, 2 * step * std::ceil(max / (2 * step))));
  a->setTickCount(3);
  a->setLabelFormat(step < 1 ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
  return a;
}

}  // namespace

void fillDiameterChart(QChart& chart, const std::vector<DiameterSeries>& series, bool micrometres) {
  clearChart(chart);
  double maxX = 0, maxY = 0;
  for (const DiameterSeries& s : series) {
    if (!s.profile.distance.empty()) maxX = std::max(maxX, s.profile.distance.back());
    for (double d : s.profile.diameter) maxY = std::max(maxY, d);
  }
  auto* x = axis(micrometres ? Text::tr("along the vessel (µm)") : Text::tr("along the vessel (px)"), maxX);
  auto* y = diameterAxis(micrometres ? Text::tr("diameter (µm)") : Text::tr("diameter (px)"), 1.05 * maxY);
  chart.addAxis(x, Qt::AlignBottom);
  chart.addAxis(y, Qt::AlignLeft);
  for (const DiameterSeries& s : series) {
    auto* line = new QLineSeries;
    line->setName(s.roi);
    line->setPen(QPen(s.colour, 2));
    for (size_t i = 0; i < s.profile.distance.size(); ++i) line->append(s.profile.distance[i], s.profile.diameter[i]);
    chart.addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  chart.legend()->setVisible(series.size() > 1);
}

}  // namespace wsi::ui
