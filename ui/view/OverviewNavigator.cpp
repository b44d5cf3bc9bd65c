#include "ui/view/OverviewNavigator.h"

#include <QMouseEvent>
#include <QPainter>
#include <exception>

#include "ui/view/SlideView.h"
#include "ui/view/TileLoader.h"

namespace wsi::ui {

OverviewNavigator::OverviewNavigator(SlideView* view) : QWidget(view), m_view(view) {
  m_pool.setMaxThreadCount(1);
  setCursor(Qt::PointingHandCursor);
  setToolTip(tr("Overview: click or drag to move the view"));
  view->installEventFilter(this);
  connect(view, &SlideView::viewChanged, this, [this] {
    if (m_view->slide() != m_slide) onSlide();
    place();
    update();
  });
  hide();
}

OverviewNavigator::~OverviewNavigator() {
  m_pool.clear();
  m_pool.waitForDone();
}

void OverviewNavigator::setEnabledByUser(bool on) {
  m_wanted = on;
  place();
}

void OverviewNavigator::onSlide() {
  m_slide = m_view->slide();
  m_thumb = QImage();
  const int generation = ++m_generation;
  if (!m_slide) return;
  m_pool.start([this, slide = m_slide, generation] {
    QImage image;
    try {
      image = TileLoader::toQImage(slide->thumbnail(kSide));
    } catch (const std::exception&) {
      // no overview for an unreadable slide: the view itself shows the error
    }
    QMetaObject::invokeMethod(
        this,
        [this, image, generation] {
          if (generation != m_generation) return;
          m_thumb = image;
          place();
          update();
        },
        Qt::QueuedConnection);
  });
}

QRectF OverviewNavigator::imageRect() const { return QRectF(rect()).adjusted(3, 3, -3, -3); }

void OverviewNavigator::place() {
  // Only useful when part of the slide is out of view.
  const bool whole = m_view->scale() <= m_view->fitScale() * 1.001;
  if (!m_wanted || !m_slide || m_thumb.isNull() || whole) return hide();
  const QSize s = m_thumb.size().scaled(kSide, kSide, Qt::KeepAspectRatio) + QSize(6, 6);
  setGeometry(m_view->width() - s.width() - 10, 10, s.width(), s.height());
  show();
  raise();
}

QRectF OverviewNavigator::viewportFrame() const {
  if (!m_slide) return {};
  const cv::Size s0 = m_slide->levelSize(0);
  const QRectF img = imageRect();
  const double k = img.width() / double(s0.width);
  const QPointF a = m_view->widgetToLevel0(QPointF(0, 0)),
                b = m_view->widgetToLevel0(QPointF(m_view->width(), m_view->height()));
  return QRectF(img.left() + a.x() * k, img.top() + a.y() * k, (b.x() - a.x()) * k, (b.y() - a.y()) * k) & img;
}

void OverviewNavigator::centreAt(QPointF pos) {
  if (!m_slide) return;
  const QRectF img = imageRect();
  const cv::Size s0 = m_slide->levelSize(0);
  const QPointF p0((pos.x() - img.left()) / img.width() * s0.width, (pos.y() - img.top()) / img.height() * s0.height);
  m_view->setView(p0, m_view->scale());
}

void OverviewNavigator::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(255, 255, 255, 230));
  p.setPen(QColor(90, 90, 90));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
  if (!m_thumb.isNull()) p.drawImage(imageRect(), m_thumb);
  p.setPen(QPen(QColor(220, 30, 30), 2));
  p.setBrush(Qt::NoBrush);
  p.drawRect(viewportFrame());
}

void OverviewNavigator::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) centreAt(e->position());
}

void OverviewNavigator::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) centreAt(e->position());
}

bool OverviewNavigator::eventFilter(QObject* watched, QEvent* e) {
  if (watched == m_view && e->type() == QEvent::Resize) place();
  return QWidget::eventFilter(watched, e);
}

}  // namespace wsi::ui
