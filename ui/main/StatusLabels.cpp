#include "ui/main/StatusLabels.h"

#include <QLabel>
#include <QLocale>
#include <QStatusBar>
#include <QtMath>
#include <algorithm>
#include <cmath>

#include "ui/view/Magnification.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {

StatusLabels::StatusLabels(SlideView& view, QStatusBar& bar, QObject* parent)
    : QObject(parent), m_view(view), m_position(new QLabel), m_zoom(new QLabel), m_mpp(new QLabel),
      m_slice(new QLabel) {
  m_position->setObjectName(QStringLiteral("cursorPosition"));
  m_zoom->setObjectName(QStringLiteral("zoomLevel"));
  m_position->setMinimumWidth(300);  // fixed room: the bar does not jump while the mouse moves
  m_zoom->setMinimumWidth(150);
  for (QLabel* l : {m_position, m_zoom, m_mpp, m_slice}) {
    l->setMinimumWidth(std::max(l->minimumWidth(), 90));
    bar.addPermanentWidget(l);
  }
  connect(&view, &SlideView::viewChanged, this, &StatusLabels::onViewChanged);
  connect(&view, &SlideView::cursorMoved, this, &StatusLabels::onCursor);
  onViewChanged();
}

QString StatusLabels::position(QPointF p, double mpp) {
  const QLocale locale;
  const QString px = tr("x %1, y %2 px").arg(locale.toString(qFloor(p.x()))).arg(locale.toString(qFloor(p.y())));
  if (!(mpp > 0)) return px;
  return tr("%1 · %2, %3 µm").arg(px, locale.toString(p.x() * mpp, 'f', 1), locale.toString(p.y() * mpp, 'f', 1));
}

void StatusLabels::onCursor(QPointF level0, bool inside) {
  const auto& slide = m_view.slide();
  const double mpp = slide && slide->mppX() ? *slide->mppX() : 0;
  m_position->setText(inside && slide ? position(level0, mpp) : QString());
}

QString StatusLabels::positionText() const { return m_position->text(); }
QString StatusLabels::zoomText() const { return m_zoom->text(); }

void StatusLabels::onViewChanged() {
  const auto& slide = m_view.slide();
  if (!slide) {
    m_position->clear();
    m_zoom->clear();
    m_mpp->clear();
    return;
  }
  const QLocale locale;
  const double percent = m_view.scale() * 100.0;
  QString zoom = tr("Zoom %1 %").arg(locale.toString(percent, 'f', percent < 10 ? 1 : 0));
  const auto mpp = slide->mppX();
  if (mpp) zoom = tr("%1 (%2)").arg(zoom, magnificationText(magnificationAt(m_view.scale(), *mpp)));
  m_zoom->setText(zoom);
  m_mpp->setText(mpp ? tr("%1 µm/px").arg(locale.toString(*mpp, 'f', 3)) : tr("µm/px unknown"));
}

void StatusLabels::setSlice(int current, int count, const QString& note) {
  QString text = current > 0 ? tr("Slice %1 / %2").arg(current).arg(count) : QString();
  if (current > 0 && !note.isEmpty()) text += QStringLiteral(" · ") + note;
  m_slice->setText(text);
}

}  // namespace wsi::ui
