#pragma once
// How the alignment check composes the section on screen (`current`) with the previous one: side
// by side, blend, checkerboard, difference or flicker, plus the lumen-mask contours of the previous
// section (blue) and of the current one (green). Pure drawing with QPainter, in image px.
#include <QImage>
#include <QPolygonF>
#include <QSize>
#include <QVector>
#include <memory>

namespace wsi::ui {

enum class CheckMode { SideBySide, Blend, Checkerboard, Difference, Flicker };

struct CheckContent {
  std::shared_ptr<const QImage> current, previous;  // either may be null (not rendered, none)
  QSize imageSize;                                  // size of one rendered section
  CheckMode mode = CheckMode::SideBySide;
  double blend = 0.5;                                    // weight of `current` in Blend mode
  int tile = 64;                                         // checkerboard tile side in image px
  bool flickerCurrent = true;                            // Flicker mode: which one is shown now
  QVector<QPolygonF> contoursPrevious, contoursCurrent;  // in mask px
  double maskScale = 1;                                  // image px per mask px
  QPointF maskOrigin;                                    // image px of mask px (0, 0) (masks made for another box)
  QImage editMask;  // the current section's mask while editing (Indexed8 0/255), or null
};

// Size of the whole composition in image px (two panels side by side, else one).
QSize compositeSize(const CheckContent& c);
// The top-left of the panel showing `current` (the one that is edited), in image px.
QPointF currentPanelOrigin(const CheckContent& c);
// Draws the composition with (0,0) at the painter's origin, one painter unit per image px.
void paintComposite(QPainter& p, const CheckContent& c);

constexpr QRgb kPreviousContour = 0xff0000ff;  // blue: section i
constexpr QRgb kCurrentContour = 0xff00ff00;   // green: section i + 1

}  // namespace wsi::ui
