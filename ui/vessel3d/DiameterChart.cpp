#include "ui/vessel3d/DiameterChart.h"

#include <QChart>
#include <QCoreApplication>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>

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

}  // namespace

void fillDiameterChart(QChart& chart, const std::vector<DiameterSeries>& series, bool micrometres) {
  clearChart(chart);
  double maxX = 0, maxY = 0;
  for (const DiameterSeries& s : series) {
    if (!s.profile.distance.empty()) maxX = std::max(maxX, s.profile.distance.back());
    for (double d : s.profile.diameter) maxY = std::max(maxY, d);
  }
  auto* x = axis(micrometres ? Text::tr("along the vessel (µm)") : Text::tr("along the vessel (px)"), maxX);
  auto* y = axis(micrometres ? Text::tr("diameter (µm)") : Text::tr("diameter (px)"), 1.1 * maxY);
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
