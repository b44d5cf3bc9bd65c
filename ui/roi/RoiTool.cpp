#include "ui/roi/RoiTool.h"

#include <QMouseEvent>
#include <QPainter>
#include <cmath>

#include "ui/roi/RoiModel.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {
namespace {
constexpr double kHandle = 5.0;  // half size of a handle, widget px

QPointF handlePoint(const QRectF& r, int h) {
  switch (h) {
    case 0: return r.topLeft();
    case 1: return r.topRight();
    case 2: return r.bottomRight();
    case 3: return r.bottomLeft();
    case 4: return QPointF(r.center().x(), r.top());
    case 5: return QPointF(r.right(), r.center().y());
    case 6: return QPointF(r.center().x(), r.bottom());
    default: return QPointF(r.left(), r.center().y());
  }
}

QRect toLevel0Rect(const QRectF& r) {
  const QRectF n = r.normalized();
  const int x0 = int(std::lround(n.left())), y0 = int(std::lround(n.top()));
  return QRect(x0, y0, int(std::lround(n.right())) - x0, int(std::lround(n.bottom())) - y0);
}
}  // namespace

RoiTool::RoiTool(RoiModel* model, SlideView* view, QObject* parent) : QObject(parent), m_model(model), m_view(view) {
  connect(m_model, &RoiModel::changed, m_view, qOverload<>(&QWidget::update));
  connect(m_model, &RoiModel::selectionChanged, m_view, qOverload<>(&QWidget::update));
}

void RoiTool::setActive(bool active) {
  if (active == m_active) return;
  m_active = active;
  m_drag = Drag::None;
  m_view->setCursor(active ? Qt::CrossCursor : Qt::ArrowCursor);
  m_view->update();
  Q_EMIT activeChanged(active);
}

void RoiTool::setOnReference(bool onReference) {
  m_onReference = onReference;
  m_view->update();
}

int RoiTool::handleAt(QPointF w, const QRectF& box) const {
  for (int h = 0; h < 8; ++h) {
    const QPointF d = w - handlePoint(box, h);
    if (std::abs(d.x()) <= kHandle + 1 && std::abs(d.y()) <= kHandle + 1) return h;
  }
  return -1;
}

int RoiTool::roiAt(QPointF w) const {
  for (int i = m_model->count() - 1; i >= 0; --i) {
    if (m_view->level0ToWidget(QRectF(m_model->item(i).box0)).contains(w)) return i;
  }
  return -1;
}

bool RoiTool::mousePress(QMouseEvent* e, SlideView& view) {
  if (!m_active || e->button() != Qt::LeftButton || !view.slide()) return false;
  const QPointF w = e->position();
  m_start0 = view.widgetToLevel0(w);
  const int sel = m_model->selected();
  if (sel >= 0) {
    const QRectF box = view.level0ToWidget(QRectF(m_model->item(sel).box0));
    const int h = handleAt(w, box);
    if (h >= 0) {
      m_drag = Drag::Resize;
      m_handle = h;
      m_dragIndex = sel;
      m_startBox0 = m_preview0 = QRectF(m_model->item(sel).box0);
      return true;
    }
  }
  const int hit = roiAt(w);
  if (hit >= 0) {
    m_model->setSelected(hit);
    m_drag = Drag::Move;
    m_dragIndex = hit;
    m_startBox0 = m_preview0 = QRectF(m_model->item(hit).box0);
    return true;
  }
  m_model->setSelected(-1);
  m_drag = Drag::Draw;
  m_dragIndex = -1;
  m_preview0 = QRectF(m_start0, m_start0);
  return true;
}

QRectF RoiTool::draggedBox(QPointF p0) const {
  const QPointF d = p0 - m_start0;
  if (m_drag == Drag::Draw) return QRectF(m_start0, p0).normalized();
  if (m_drag == Drag::Move) return m_startBox0.translated(d);
  QRectF r = m_startBox0;
  const bool left = m_handle == 0 || m_handle == 3 || m_handle == 7;
  const bool right = m_handle == 1 || m_handle == 2 || m_handle == 5;
  const bool top = m_handle == 0 || m_handle == 1 || m_handle == 4;
  const bool bottom = m_handle == 2 || m_handle == 3 || m_handle == 6;
  if (left) r.setLeft(r.left() + d.x());
  if (right) r.setRight(r.right() + d.x());
  if (top) r.setTop(r.top() + d.y());
  if (bottom) r.setBottom(r.bottom() + d.y());
  return r.normalized();
}

bool RoiTool::mouseMove(QMouseEvent* e, SlideView& view) {
  if (!m_active) return false;
  if (m_drag == Drag::None) {
    const int sel = m_model->selected();
    const bool onHandle =
        sel >= 0 && handleAt(e->position(), view.level0ToWidget(QRectF(m_model->item(sel).box0))) >= 0;
    view.setCursor(onHandle ? Qt::SizeAllCursor : roiAt(e->position()) >= 0 ? Qt::OpenHandCursor : Qt::CrossCursor);
    return false;
  }
  m_preview0 = draggedBox(view.widgetToLevel0(e->position()));
  view.update();
  return true;
}

bool RoiTool::mouseRelease(QMouseEvent* e, SlideView& view) {
  if (!m_active || m_drag == Drag::None || e->button() != Qt::LeftButton) return false;
  m_preview0 = draggedBox(view.widgetToLevel0(e->position()));
  const QRect box0 = toLevel0Rect(m_preview0);
  const QRectF boxW = view.level0ToWidget(m_preview0);
  if (m_drag == Drag::Draw) {
    // A click without a real drag only clears the selection.
    if (boxW.width() >= 4 && boxW.height() >= 4 && !box0.isEmpty()) m_model->addRoi(box0);
  } else if (m_dragIndex >= 0 && m_dragIndex < m_model->count()) {
    if (m_drag == Drag::Move && !m_model->bounds().isEmpty()) {
      // Moving keeps the size: shift the box back inside the slide instead of cutting it.
      QRect moved = box0;
      moved.moveLeft(std::clamp(moved.left(), 0, std::max(0, m_model->bounds().width() - moved.width())));
      moved.moveTop(std::clamp(moved.top(), 0, std::max(0, m_model->bounds().height() - moved.height())));
      m_model->setBox(m_dragIndex, moved);
    } else {
      m_model->setBox(m_dragIndex, box0);
    }
  }
  m_drag = Drag::None;
  view.update();
  return true;
}

void RoiTool::paintRoi(QPainter& p, const SlideView& view, int i) const {
  const RoiItem& roi = m_model->item(i);
  const bool selected = i == m_model->selected();
  const bool editing = m_drag != Drag::None && m_dragIndex == i;
  const QRectF r = view.level0ToWidget(editing ? m_preview0 : QRectF(roi.box0));
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(roi.colour, selected ? 3 : 2, m_onReference ? Qt::SolidLine : Qt::DashLine));
  p.drawRect(r);
  const QString label = roi.name + QStringLiteral("  ") + m_model->sizeText(i);
  const QFontMetrics fm = p.fontMetrics();
  const QRectF textRect(r.left(), r.top() - fm.height() - 4, fm.horizontalAdvance(label) + 8, fm.height() + 4);
  p.fillRect(textRect, QColor(roi.colour.red(), roi.colour.green(), roi.colour.blue(), 200));
  p.setPen(Qt::white);
  p.drawText(textRect, Qt::AlignCenter, label);
  if (selected && m_active) {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(Qt::white);
    for (int h = 0; h < 8; ++h) {
      const QPointF c = handlePoint(r, h);
      p.drawRect(QRectF(c.x() - kHandle, c.y() - kHandle, 2 * kHandle, 2 * kHandle));
    }
  }
}

void RoiTool::paintOverlay(QPainter& p, const SlideView& view) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, false);
  for (int i = 0; i < m_model->count(); ++i) paintRoi(p, view, i);
  if (m_drag == Drag::Draw) {
    p.setPen(QPen(m_model->nextColour(), 2, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawRect(view.level0ToWidget(m_preview0));
  }
  p.restore();
}

}  // namespace wsi::ui
