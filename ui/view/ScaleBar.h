#pragma once
// The slide view's scale bar (bottom left, as in QuPath and ASAP): a bar of a round length — 1, 2
// or 5 × 10ⁿ µm (mm from 1 mm on) — between about 60 and 150 screen px long at the current zoom; in
// level-0 px when the slide does not record its µm per pixel.
#include <QRect>
#include <QString>

class QPainter;

namespace wsi::ui {

struct ScaleBar {
  double screenPx = 0;  // length on screen
  double length = 0;    // in µm (or level-0 px without mpp)
  QString label;        // "100 µm", "2 mm", "500 px"
};

// `scale`: screen px per level-0 px; `mpp` <= 0: unknown.
ScaleBar scaleBarFor(double scale, double mpp, double targetPx = 100);
// Draws `bar` in the bottom-left corner of `area` (white box, black bar and label).
void paintScaleBar(QPainter& painter, const QRect& area, const ScaleBar& bar);

}  // namespace wsi::ui
