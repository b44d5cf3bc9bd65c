#pragma once
// The drawing surface of the alignment check: paints a CheckContent fitted to the widget (wheel
// zooms about the cursor, right or middle drag pans, left drag pans too unless editing), turns
// left drags into brush strokes in image px of the current panel, and takes its keys before the
// main window's shortcuts while it has the focus (PgUp/PgDn, [ ], B C D F S, Ctrl+Z / Ctrl+Y).
#include <QWidget>

#include "ui/check/CheckCompose.h"

namespace wsi::ui {

class CheckCanvas : public QWidget {
  Q_OBJECT
 public:
  explicit CheckCanvas(QWidget* parent = nullptr);

  void setContent(CheckContent content);
  const CheckContent& content() const { return m_content; }
  void setPlaceholder(const QString& text);
  void setEditing(bool on);
  bool editing() const { return m_editing; }
  void setBrushRadius(double imagePx) {
    m_brushRadius = imagePx;
    update();
  }

  void fit();                 // the whole composition in the widget
  void setZoom(double zoom);  // widget px per image px, about the widget centre
  double zoom() const { return m_zoom; }
  QPointF widgetToImage(QPointF widget) const;  // composition px
  QPointF imageToWidget(QPointF image) const;
  // Widget position of image px `p` of the current panel (for tests and the brush).
  QPointF currentToWidget(QPointF p) const { return imageToWidget(p + currentPanelOrigin(m_content)); }

 Q_SIGNALS:
  void navigate(int delta);
  void modeRequested(wsi::ui::CheckMode mode);
  void undoRequested();
  void redoRequested();
  // A brush stroke in image px of the current panel; `erase` when Shift was held at the press.
  void strokeStarted(QPointF imagePx, bool erase);
  void strokeMoved(QPointF imagePx, bool erase);
  void strokeFinished();
  void zoomChanged(double zoom);

 protected:
  bool event(QEvent* e) override;
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void leaveEvent(QEvent*) override;

 public:
  // PgUp/PgDn, [ ], B C D F S, Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y: the keys keyPressEvent turns into signals.
  bool handlesKey(const QKeyEvent* e) const;

 private:
  QPointF toCurrent(QPointF widget) const { return widgetToImage(widget) - currentPanelOrigin(m_content); }

  CheckContent m_content;
  QString m_placeholder;
  QSize m_lastComposite;
  double m_zoom = 1;
  QPointF m_offset;  // widget position of composition px (0, 0)
  bool m_fitted = true;
  bool m_editing = false;
  bool m_stroking = false;
  bool m_strokeErase = false;
  bool m_panning = false;
  QPointF m_lastMouse;
  QPointF m_cursor{-1, -1};
  double m_brushRadius = 8;
};

}  // namespace wsi::ui
