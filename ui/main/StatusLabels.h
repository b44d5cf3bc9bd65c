#pragma once
// The main window's permanent status-bar fields, following the slide view: the cursor position in
// level-0 px and in µm, the zoom with the equivalent objective magnification, the µm per pixel and
// the current slice. Numbers in the locale's format, never in e-notation.
#include <QObject>
#include <QPointF>

class QLabel;
class QStatusBar;

namespace wsi::ui {

class SlideView;

class StatusLabels : public QObject {
  Q_OBJECT
 public:
  StatusLabels(SlideView& view, QStatusBar& bar, QObject* parent = nullptr);

  void setSlice(int current, int count, const QString& note = {});  // 1-based; 0 = none; note after a dot
  QString positionText() const;
  QString zoomText() const;

  // "x 1 234, y 567 px · 290.1, 133.2 µm" for a level-0 point (µm part only with a known mpp).
  static QString position(QPointF level0, double mpp);

 private:
  void onViewChanged();
  void onCursor(QPointF level0, bool inside);

  SlideView& m_view;
  QLabel* m_position;
  QLabel* m_zoom;
  QLabel* m_mpp;
  QLabel* m_slice;
};

}  // namespace wsi::ui
