#include "ui/check/CheckCanvas.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace wsi::ui {

CheckCanvas::CheckCanvas(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 160);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void CheckCanvas::setContent(CheckContent content) {
  m_content = std::move(content);
  const QSize size = compositeSize(m_content);
  if (size != m_lastComposite) {  // a new frame, resolution or layout: fit again
    m_lastComposite = size;
    m_fitted = true;
  }
  if (m_fitted) fit();
  update();
}

void CheckCanvas::setPlaceholder(const QString& text) {
  m_placeholder = text;
  update();
}

void CheckCanvas::setEditing(bool on) {
  m_editing = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  update();
}

void CheckCanvas::fit() {
  const QSize s = compositeSize(m_content);
  if (s.isEmpty() || width() <= 0 || height() <= 0) return;
  m_zoom = std::min(double(width()) / s.width(), double(height()) / s.height());
  m_offset = QPointF((width() - s.width() * m_zoom) / 2, (height() - s.height() * m_zoom) / 2);
  m_fitted = true;
  update();
  Q_EMIT zoomChanged(m_zoom);
}

void CheckCanvas::setZoom(double zoom) {
  const QPointF centre(width() / 2.0, height() / 2.0);
  const QPointF image = widgetToImage(centre);
  m_zoom = std::clamp(zoom, 0.01, 32.0);
  m_offset = centre - image * m_zoom;
  m_fitted = false;
  update();
  Q_EMIT zoomChanged(m_zoom);
}

QPointF CheckCanvas::widgetToImage(QPointF widget) const { return (widget - m_offset) / m_zoom; }
QPointF CheckCanvas::imageToWidget(QPointF image) const { return image * m_zoom + m_offset; }

void CheckCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Dark));
  if (m_content.imageSize.isEmpty() || (!m_content.current && !m_content.previous)) {
    p.setPen(palette().color(QPalette::BrightText));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_placeholder);
    return;
  }
  p.save();
  p.translate(m_offset);
  p.scale(m_zoom, m_zoom);
  paintComposite(p, m_content);
  p.restore();
  if (m_editing && m_cursor.x() >= 0) {  // the brush outline
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(Qt::white, 1, Qt::DashLine));
    p.drawEllipse(m_cursor, m_brushRadius * m_zoom, m_brushRadius * m_zoom);
  }
}

void CheckCanvas::resizeEvent(QResizeEvent*) {
  if (m_fitted) fit();
}

void CheckCanvas::wheelEvent(QWheelEvent* e) {
  const double factor = std::pow(1.0015, e->angleDelta().y());
  const QPointF at = e->position();
  const QPointF image = widgetToImage(at);
  m_zoom = std::clamp(m_zoom * factor, 0.01, 32.0);
  m_offset = at - image * m_zoom;
  m_fitted = false;
  update();
  Q_EMIT zoomChanged(m_zoom);
}

void CheckCanvas::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  m_lastMouse = e->position();
  if (e->button() == Qt::LeftButton && m_editing) {
    m_stroking = true;
    m_strokeErase = e->modifiers() & Qt::ShiftModifier;  // Shift at the press: the whole stroke erases
    Q_EMIT strokeStarted(toCurrent(e->position()), m_strokeErase);
  } else {
    m_panning = true;
  }
}

void CheckCanvas::mouseMoveEvent(QMouseEvent* e) {
  m_cursor = e->position();
  if (m_stroking) Q_EMIT strokeMoved(toCurrent(e->position()), m_strokeErase);
  else if (m_panning) {
    m_offset += e->position() - m_lastMouse;
    m_fitted = false;
  }
  m_lastMouse = e->position();
  update();
}

void CheckCanvas::mouseReleaseEvent(QMouseEvent*) {
  if (m_stroking) {
    m_stroking = false;
    Q_EMIT strokeFinished();
  }
  m_panning = false;
}

void CheckCanvas::leaveEvent(QEvent*) {
  m_cursor = {-1, -1};
  update();
}

bool CheckCanvas::handlesKey(const QKeyEvent* e) const {
  const auto mods = e->modifiers() & ~Qt::KeypadModifier;
  if (mods == Qt::ControlModifier || mods == (Qt::ControlModifier | Qt::ShiftModifier))
    return e->key() == Qt::Key_Z || e->key() == Qt::Key_Y;
  if (mods != Qt::NoModifier) return false;
  switch (e->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
    case Qt::Key_BracketLeft:
    case Qt::Key_BracketRight:
    case Qt::Key_B:
    case Qt::Key_C:
    case Qt::Key_D:
    case Qt::Key_F:
    case Qt::Key_S: return true;
    default: return false;
  }
}

bool CheckCanvas::event(QEvent* e) {
  // Keys the main window also binds (PgUp/PgDn, F, Ctrl+Z) go to this view while it has the focus.
  if (e->type() == QEvent::ShortcutOverride && handlesKey(static_cast<QKeyEvent*>(e))) {
    e->accept();
    return true;
  }
  return QWidget::event(e);
}

void CheckCanvas::keyPressEvent(QKeyEvent* e) {
  if (!handlesKey(e)) return QWidget::keyPressEvent(e);
  const bool ctrl = e->modifiers() & Qt::ControlModifier, shift = e->modifiers() & Qt::ShiftModifier;
  if (ctrl) {
    if (e->key() == Qt::Key_Z && !shift) Q_EMIT undoRequested();
    else Q_EMIT redoRequested();
    return;
  }
  switch (e->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_BracketLeft: Q_EMIT navigate(-1); break;
    case Qt::Key_PageDown:
    case Qt::Key_BracketRight: Q_EMIT navigate(1); break;
    case Qt::Key_B: Q_EMIT modeRequested(CheckMode::Blend); break;
    case Qt::Key_C: Q_EMIT modeRequested(CheckMode::Checkerboard); break;
    case Qt::Key_D: Q_EMIT modeRequested(CheckMode::Difference); break;
    case Qt::Key_F: Q_EMIT modeRequested(CheckMode::Flicker); break;
    case Qt::Key_S: Q_EMIT modeRequested(CheckMode::SideBySide); break;
    default: break;
  }
}

}  // namespace wsi::ui
