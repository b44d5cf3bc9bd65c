#pragma once
// The ROI tool over the slide view: always paints the ROIs with their labels; in ROI mode the left
// mouse draws a new box, selects one, moves it (drag inside) or resizes it (drag a handle).
#include <QObject>
#include <QPointF>
#include <QRectF>

#include "ui/view/ViewOverlay.h"

namespace wsi::ui {

class RoiModel;

class RoiTool : public QObject, public ViewOverlay {
  Q_OBJECT
 public:
  RoiTool(RoiModel* model, SlideView* view, QObject* parent = nullptr);

  bool isActive() const { return m_active; }
  void setActive(bool active);
  // False while another slice than the reference is shown: the boxes are then drawn dashed (they
  // are the reference's coordinates, not registered onto this slice).
  void setOnReference(bool onReference);

  void paintOverlay(QPainter& painter, const SlideView& view) override;
  bool mousePress(QMouseEvent* e, SlideView& view) override;
  bool mouseMove(QMouseEvent* e, SlideView& view) override;
  bool mouseRelease(QMouseEvent* e, SlideView& view) override;

 Q_SIGNALS:
  void activeChanged(bool active);

 private:
  enum class Drag { None, Draw, Move, Resize };
  // Handles 0..7: corners TL, TR, BR, BL then edges T, R, B, L; -1 none.
  int handleAt(QPointF widget, const QRectF& boxWidget) const;
  int roiAt(QPointF widget) const;
  QRectF draggedBox(QPointF level0) const;
  void paintRoi(QPainter& p, const SlideView& view, int index) const;

  RoiModel* m_model;
  SlideView* m_view;
  bool m_active = false;
  bool m_onReference = true;
  Drag m_drag = Drag::None;
  int m_dragIndex = -1;
  int m_handle = -1;
  QPointF m_start0;    // level-0 point where the drag began
  QRectF m_startBox0;  // the box when the drag began
  QRectF m_preview0;   // the box being drawn or edited
};

}  // namespace wsi::ui
