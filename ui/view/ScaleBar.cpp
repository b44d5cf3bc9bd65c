#include "ui/view/ScaleBar.h"

#include <QCoreApplication>
#include <QLocale>
#include <QPainter>
#include <cmath>

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::SlideView)
};

// The largest 1, 2 or 5 × 10ⁿ not above `value`.
double roundLength(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double f : {5.0, 2.0, 1.0})
    if (f * decade <= value) return f * decade;
  return decade;
}

}  // namespace

ScaleBar scaleBarFor(double scale, double mpp, double targetPx) {
  ScaleBar bar;
  if (!(scale > 0)) return bar;
  const bool physical = mpp > 0;
  const double unitsPerScreenPx = physical ? mpp / scale : 1.0 / scale;
  bar.length = roundLength(1.5 * targetPx * unitsPerScreenPx);
  bar.screenPx = bar.length / unitsPerScreenPx;
  const QLocale locale;
  if (!physical) bar.label = Text::tr("%1 px").arg(locale.toString(bar.length, 'f', 0));
  else if (bar.length >= 1000) bar.label = Text::tr("%1 mm").arg(locale.toString(bar.length / 1000, 'g', 3));
  else if (bar.length >= 1) bar.label = Text::tr("%1 µm").arg(locale.toString(bar.length, 'f', 0));
  else bar.label = Text::tr("%1 µm").arg(locale.toString(bar.length, 'g', 2));
  return bar;
}

void paintScaleBar(QPainter& p, const QRect& area, const ScaleBar& bar) {
  if (bar.screenPx <= 0) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm = p.fontMetrics();
  const int w = int(std::lround(bar.screenPx));
  const int boxW = std::max(w, fm.horizontalAdvance(bar.label)) + 16;
  const int boxH = fm.height() + 18;
  const QRect box(area.left() + 10, area.bottom() - boxH - 10, boxW, boxH);
  p.fillRect(box, QColor(255, 255, 255, 215));
  p.setPen(QColor(20, 20, 20));
  p.drawText(QRect(box.left(), box.top() + 2, boxW, fm.height()), Qt::AlignCenter, bar.label);
  const int y = box.bottom() - 7;
  p.fillRect(QRect(box.left() + 8, y - 3, w, 5), QColor(20, 20, 20));
  p.restore();
}

}  // namespace wsi::ui
