#include "ui/suggest/SuggestionOverlay.h"

#include <QMouseEvent>
#include <QPainter>

#include "ui/view/SlideView.h"

namespace wsi::ui {

namespace {

constexpr double kButton = 18;             // px, side of the ✓ / ✕ buttons
const QColor kSuggestColour(255, 214, 0);  // amber: no ROI palette colour, visible on H&E and glass
const QColor kAcceptColour(40, 150, 60), kDismissColour(190, 50, 40);

}  // namespace

SuggestionOverlay::SuggestionOverlay(QObject* parent) : QObject(parent) {}

void SuggestionOverlay::setSuggestions(std::vector<VesselSuggestion> suggestions) {
  m_suggestions = std::move(suggestions);
  Q_EMIT changed();
}

void SuggestionOverlay::remove(int index) {
  if (index < 0 || index >= static_cast<int>(m_suggestions.size())) return;
  m_suggestions.erase(m_suggestions.begin() + index);
  Q_EMIT changed();
}

void SuggestionOverlay::setShown(bool shown) {
  m_shown = shown;
  Q_EMIT changed();
}

QRectF SuggestionOverlay::buttonRect(int index, const SlideView& view, int slot) const {
  const cv::Rect& b = m_suggestions.at(static_cast<size_t>(index)).box0;
  const QRectF r = view.level0ToWidget(QRectF(b.x, b.y, b.width, b.height));
  // slot 0 (✕) in the corner, slot 1 (✓) left of it; inside the box, just below its top edge
  return {r.right() - (slot + 1) * (kButton + 3), r.top() + 3, kButton, kButton};
}

QRectF SuggestionOverlay::acceptButton(int index, const SlideView& view) const { return buttonRect(index, view, 1); }
QRectF SuggestionOverlay::dismissButton(int index, const SlideView& view) const { return buttonRect(index, view, 0); }

void SuggestionOverlay::paintOverlay(QPainter& p, const SlideView& view) {
  if (!m_shown || m_suggestions.empty()) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const QFontMetrics fm = p.fontMetrics();
  for (int i = 0; i < static_cast<int>(m_suggestions.size()); ++i) {
    const VesselSuggestion& s = m_suggestions[static_cast<size_t>(i)];
    const QRectF r = view.level0ToWidget(QRectF(s.box0.x, s.box0.y, s.box0.width, s.box0.height));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::black, 4, Qt::SolidLine));  // a dark halo keeps the dashes visible on pale glass
    p.drawRect(r);
    p.setPen(QPen(kSuggestColour, 2, Qt::DashLine));
    p.drawRect(r);
    // A lumen found by the wall around it, most of it plasma or red cells rather than glass.
    const QString label = (s.filled ? tr("%1 · score %2 · filled lumen") : tr("%1 · score %2"))
                              .arg(QString::fromStdString(s.name))
                              .arg(s.score, 0, 'f', 2);
    const QRectF text(r.left(), r.bottom() + 2, fm.horizontalAdvance(label) + 8, fm.height() + 4);
    p.fillRect(text, QColor(0, 0, 0, 170));
    p.setPen(kSuggestColour);
    p.drawText(text, Qt::AlignCenter, label);
    const QRectF ok = acceptButton(i, view), no = dismissButton(i, view);
    p.setPen(QPen(Qt::white, 1));
    p.setBrush(kAcceptColour);
    p.drawRoundedRect(ok, 3, 3);
    p.setBrush(kDismissColour);
    p.drawRoundedRect(no, 3, 3);
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(QPointF(ok.left() + 4, ok.center().y()), QPointF(ok.center().x() - 1, ok.bottom() - 5));  // ✓
    p.drawLine(QPointF(ok.center().x() - 1, ok.bottom() - 5), QPointF(ok.right() - 4, ok.top() + 4));
    p.drawLine(no.topLeft() + QPointF(5, 5), no.bottomRight() - QPointF(5, 5));  // ✕
    p.drawLine(QPointF(no.right() - 5, no.top() + 5), QPointF(no.left() + 5, no.bottom() - 5));
  }
  p.restore();
}

bool SuggestionOverlay::mousePress(QMouseEvent* e, SlideView& view) {
  if (!m_shown || e->button() != Qt::LeftButton) return false;
  for (int i = static_cast<int>(m_suggestions.size()) - 1; i >= 0; --i) {
    if (acceptButton(i, view).contains(e->position())) {
      Q_EMIT accepted(i);
      return true;
    }
    if (dismissButton(i, view).contains(e->position())) {
      Q_EMIT dismissed(i);
      return true;
    }
  }
  return false;
}

}  // namespace wsi::ui
