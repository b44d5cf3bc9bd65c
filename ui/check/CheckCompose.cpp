#include "ui/check/CheckCompose.h"

#include <QPainter>
#include <QPen>
#include <algorithm>

namespace wsi::ui {
namespace {

int gapOf(const CheckContent& c) { return std::max(8, c.imageSize.width() / 64); }

void drawImage(QPainter& p, const std::shared_ptr<const QImage>& img, QPointF at, qreal opacity = 1) {
  if (!img) return;
  p.setOpacity(opacity);
  p.drawImage(at, *img);
  p.setOpacity(1);
}

void drawCheckerboard(QPainter& p, const CheckContent& c) {
  drawImage(p, c.previous, {0, 0});
  if (!c.current) return;
  const int t = std::max(1, c.tile), w = c.imageSize.width(), h = c.imageSize.height();
  for (int y = 0; y < h; y += t)
    for (int x = (y / t) % 2 == 0 ? 0 : t; x < w; x += 2 * t) {
      const QRect r(x, y, std::min(t, w - x), std::min(t, h - y));
      p.drawImage(r.topLeft(), *c.current, r);
    }
}

void drawDifference(QPainter& p, const CheckContent& c) {
  p.fillRect(QRect(QPoint(0, 0), c.imageSize), Qt::black);
  drawImage(p, c.current, {0, 0});
  if (!c.previous) return;
  p.setCompositionMode(QPainter::CompositionMode_Difference);
  p.drawImage(QPointF(0, 0), *c.previous);
  p.setCompositionMode(QPainter::CompositionMode_SourceOver);
}

void drawContours(QPainter& p, const CheckContent& c, QPointF origin) {
  p.save();
  p.translate(origin + c.maskOrigin);
  p.scale(c.maskScale, c.maskScale);
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setBrush(Qt::NoBrush);
  for (const auto& [polys, colour] :
       {std::pair{&c.contoursPrevious, kPreviousContour}, std::pair{&c.contoursCurrent, kCurrentContour}}) {
    QPen pen{QColor::fromRgb(colour)};
    pen.setWidth(2);
    pen.setCosmetic(true);  // 2 screen px whatever the zoom
    p.setPen(pen);
    for (const QPolygonF& poly : *polys) p.drawPolygon(poly);
  }
  p.restore();
}

void drawEditMask(QPainter& p, const CheckContent& c, QPointF origin) {
  if (c.editMask.isNull()) return;
  p.save();
  p.translate(origin + c.maskOrigin);
  p.scale(c.maskScale, c.maskScale);
  p.drawImage(QPointF(0, 0), c.editMask);
  p.restore();
}

}  // namespace

QSize compositeSize(const CheckContent& c) {
  if (c.mode != CheckMode::SideBySide) return c.imageSize;
  return {2 * c.imageSize.width() + gapOf(c), c.imageSize.height()};
}

QPointF currentPanelOrigin(const CheckContent& c) {
  return c.mode == CheckMode::SideBySide ? QPointF(c.imageSize.width() + gapOf(c), 0) : QPointF(0, 0);
}

void paintComposite(QPainter& p, const CheckContent& c) {
  p.save();
  p.setRenderHint(QPainter::SmoothPixmapTransform, true);
  switch (c.mode) {
    case CheckMode::SideBySide:
      drawImage(p, c.previous, {0, 0});
      drawImage(p, c.current, currentPanelOrigin(c));
      break;
    case CheckMode::Blend:
      if (!c.previous) drawImage(p, c.current, {0, 0});
      else {
        drawImage(p, c.previous, {0, 0});
        drawImage(p, c.current, {0, 0}, std::clamp(c.blend, 0.0, 1.0));
      }
      break;
    case CheckMode::Checkerboard: drawCheckerboard(p, c); break;
    case CheckMode::Difference: drawDifference(p, c); break;
    case CheckMode::Flicker: drawImage(p, c.flickerCurrent || !c.previous ? c.current : c.previous, {0, 0}); break;
  }
  drawEditMask(p, c, currentPanelOrigin(c));
  drawContours(p, c, currentPanelOrigin(c));
  if (c.mode == CheckMode::SideBySide) drawContours(p, c, {0, 0});
  p.restore();
}

}  // namespace wsi::ui
