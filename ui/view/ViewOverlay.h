#pragma once
// Something drawn over the slide and, optionally, taking the mouse (the ROI tool). The view calls
// these in widget coordinates; the overlay maps through SlideView::widgetToLevel0/level0ToWidget.
class QPainter;
class QMouseEvent;

namespace wsi::ui {

class SlideView;

class ViewOverlay {
 public:
  virtual ~ViewOverlay() = default;
  virtual void paintOverlay(QPainter& painter, const SlideView& view) = 0;
  // Return true when the event was used (the view then does not pan).
  virtual bool mousePress(QMouseEvent*, SlideView&) { return false; }
  virtual bool mouseMove(QMouseEvent*, SlideView&) { return false; }
  virtual bool mouseRelease(QMouseEvent*, SlideView&) { return false; }
};

}  // namespace wsi::ui
