// SlideView's mouse and keyboard: the overlays above the view are asked first (top to bottom),
// then the ROI overlay; middle button or Space + left button pans. Wheel zoom is in SlideView.cpp.
#include <QKeyEvent>
#include <QMouseEvent>

#include "ui/view/SlideView.h"
#include "ui/view/ViewOverlay.h"

namespace wsi::ui {

void SlideView::mousePressEvent(QMouseEvent* e) {
  const bool panButton = e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && m_spaceHeld);
  if (!panButton)
    for (auto it = m_above.rbegin(); it != m_above.rend(); ++it)
      if ((*it)->mousePress(e, *this)) return;
  if (!panButton && m_overlay && m_overlay->mousePress(e, *this)) return;
  if (panButton || e->button() == Qt::LeftButton) {
    m_panning = true;
    m_lastPan = e->position();
    setCursor(Qt::ClosedHandCursor);
  }
}

void SlideView::mouseMoveEvent(QMouseEvent* e) {
  if (m_slide) {
    const QPointF p0 = widgetToLevel0(e->position());
    const cv::Size s = m_slide->levelSize(0);
    Q_EMIT cursorMoved(p0, p0.x() >= 0 && p0.y() >= 0 && p0.x() < s.width && p0.y() < s.height);
  }
  if (m_panning) {
    panBy(e->position() - m_lastPan);
    m_lastPan = e->position();
    return;
  }
  for (auto it = m_above.rbegin(); it != m_above.rend(); ++it)
    if ((*it)->mouseMove(e, *this)) return;
  if (m_overlay) m_overlay->mouseMove(e, *this);
}

void SlideView::mouseReleaseEvent(QMouseEvent* e) {
  if (m_panning) {
    m_panning = false;
    unsetCursor();
    return;
  }
  for (auto it = m_above.rbegin(); it != m_above.rend(); ++it)
    if ((*it)->mouseRelease(e, *this)) return;
  if (m_overlay) m_overlay->mouseRelease(e, *this);
}

void SlideView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
    m_spaceHeld = true;
    setCursor(Qt::OpenHandCursor);
    return;
  }
  QWidget::keyPressEvent(e);
}

void SlideView::keyReleaseEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
    m_spaceHeld = false;
    unsetCursor();
    return;
  }
  QWidget::keyReleaseEvent(e);
}

}  // namespace wsi::ui
