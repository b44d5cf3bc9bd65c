#include "ui/view/SlideView.h"

#include <QPainter>
#include <QThread>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "ui/view/OverviewNavigator.h"
#include "ui/view/ScaleBar.h"
#include "ui/view/TileLoader.h"
#include "ui/view/ViewOverlay.h"

namespace wsi::ui {
namespace {
constexpr size_t kCacheBytes = 256u * 1024u * 1024u;
constexpr double kZoomStep = 1.25;
constexpr int kPartialRepaintMs = 30;
// A pyramid level may be drawn enlarged up to this factor: a coarser level needs far fewer tiles
// (half the side, a quarter of the reads) for a barely visible loss of sharpness.
constexpr double kMaxUpsample = 1.4;
// Tile decoding is CPU-bound: one reader per core, at least 2 (IO waits), at most 4.
int loaderThreads() { return std::clamp(QThread::idealThreadCount(), 2, 4); }
}  // namespace

SlideView::SlideView(QWidget* parent)
    : QWidget(parent), m_cache(std::make_unique<TileCache>(kCacheBytes)),
      m_loader(new TileLoader(loaderThreads(), this)) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(200, 150);
  connect(m_loader, &TileLoader::tileLoaded, this, &SlideView::onTileLoaded);
  m_repaintTimer = new QTimer(this);
  m_repaintTimer->setSingleShot(true);
  m_repaintTimer->setInterval(kPartialRepaintMs);
  connect(m_repaintTimer, &QTimer::timeout, this, &SlideView::flushDirty);
  connect(m_loader, &TileLoader::tileFailed, this, [this](const TileKey&, const QString& message) {
    if (!m_errorShown) Q_EMIT tileError(message);
    m_errorShown = true;
  });
  m_navigator = new OverviewNavigator(this);
}

void SlideView::setScaleBarVisible(bool on) {
  m_scaleBarVisible = on;
  update();
}

ScaleBar SlideView::scaleBar() const {
  return m_slide ? scaleBarFor(m_scale, m_slide->mppX().value_or(0)) : ScaleBar{};
}

SlideView::~SlideView() = default;

void SlideView::setSlide(SlidePtr slide, bool keepView) {
  m_slide = std::move(slide);
  m_slideId = m_ids.idOf(m_slide);
  m_errorShown = false;
  if (!m_slide || !keepView) {
    m_fitMode = true;
    fitToWindow();
  } else {
    setView(m_center0, m_scale);
  }
  viewModified();
}

void SlideView::clearTiles() {
  m_loader->setWanted({});
  m_cache->clear();
}

void SlideView::setPlaceholderText(const QString& text) {
  m_placeholder = text;
  update();
}

void SlideView::setOverlay(ViewOverlay* overlay) {
  m_overlay = overlay;
  update();
}

void SlideView::addOverlay(ViewOverlay* overlay) {
  if (std::find(m_above.begin(), m_above.end(), overlay) == m_above.end()) m_above.push_back(overlay);
  update();
}

void SlideView::removeOverlay(ViewOverlay* overlay) {
  m_above.erase(std::remove(m_above.begin(), m_above.end(), overlay), m_above.end());
  update();
}

QPointF SlideView::widgetToLevel0(QPointF w) const {
  const QPointF c(width() / 2.0, height() / 2.0);
  return (w - c) / m_scale + m_center0;
}

QPointF SlideView::level0ToWidget(QPointF p) const {
  const QPointF c(width() / 2.0, height() / 2.0);
  return (p - m_center0) * m_scale + c;
}

QRectF SlideView::level0ToWidget(const QRectF& r) const {
  return QRectF(level0ToWidget(r.topLeft()), level0ToWidget(r.bottomRight()));
}

double SlideView::fitScale() const {
  if (!m_slide) return 1.0;
  const cv::Size s = m_slide->levelSize(0);
  if (s.width <= 0 || s.height <= 0) return 1.0;
  return 0.97 * std::min(width() / double(s.width), height() / double(s.height));
}

double SlideView::minScale() const { return std::min(fitScale() * 0.5, 1.0); }
double SlideView::maxScale() const { return std::max(2.0, fitScale()); }

int SlideView::currentLevel() const {
  if (!m_slide) return 0;
  return m_slide->bestLevelForDownsample(kMaxUpsample / m_scale);
}

QPointF SlideView::clampCenter(QPointF c, double) const {
  if (!m_slide) return c;
  const cv::Size s = m_slide->levelSize(0);
  return QPointF(std::clamp(c.x(), 0.0, double(s.width)), std::clamp(c.y(), 0.0, double(s.height)));
}

void SlideView::setView(QPointF center0, double scale) {
  m_scale = std::clamp(scale, minScale(), maxScale());
  m_center0 = clampCenter(center0, m_scale);
  viewModified();
}

void SlideView::zoomBy(double factor, QPointF anchor) {
  // Keep the level-0 point under `anchor` where it is.
  const QPointF p0 = widgetToLevel0(anchor);
  const double s = std::clamp(m_scale * factor, minScale(), maxScale());
  const QPointF c(width() / 2.0, height() / 2.0);
  m_fitMode = false;
  setView(p0 - (anchor - c) / s, s);
}

void SlideView::zoomIn() { zoomBy(kZoomStep, QPointF(width() / 2.0, height() / 2.0)); }
void SlideView::zoomOut() { zoomBy(1.0 / kZoomStep, QPointF(width() / 2.0, height() / 2.0)); }

void SlideView::actualSize() {
  m_fitMode = false;
  setView(m_center0, 1.0);
}

void SlideView::fitToWindow() {
  m_fitMode = true;
  if (!m_slide) {
    viewModified();
    return;
  }
  const cv::Size s = m_slide->levelSize(0);
  setView(QPointF(s.width / 2.0, s.height / 2.0), fitScale());
}

void SlideView::panBy(QPointF delta) {
  m_fitMode = false;
  setView(m_center0 - delta / m_scale, m_scale);
}

void SlideView::viewModified() {
  m_changeTimer.start();
  m_waitingReady = true;
  m_dirty = QRegion();  // everything is repainted
  requestTiles();
  update();
  Q_EMIT viewChanged();
}

SlideView::TileRange SlideView::visibleTiles(int level, int margin) const {
  TileRange r;
  r.level = level;
  if (!m_slide) return r;
  const double ds = m_slide->level(level).downsample;
  const cv::Size ls = m_slide->levelSize(level);
  const QPointF a = widgetToLevel0(QPointF(0, 0)) / ds;
  const QPointF b = widgetToLevel0(QPointF(width(), height())) / ds;
  const double x0 = std::max(0.0, a.x()), y0 = std::max(0.0, a.y());
  const double x1 = std::min(double(ls.width), b.x()), y1 = std::min(double(ls.height), b.y());
  if (x1 <= x0 || y1 <= y0) return r;
  r.tx0 = int(x0 / kTileSize);
  r.ty0 = int(y0 / kTileSize);
  r.tx1 = int(std::ceil(x1 / kTileSize)) - 1;
  r.ty1 = int(std::ceil(y1 / kTileSize)) - 1;
  if (margin > 0) {
    r.tx0 = std::max(0, r.tx0 - margin);
    r.ty0 = std::max(0, r.ty0 - margin);
    r.tx1 = std::min(int(std::ceil(ls.width / double(kTileSize))) - 1, r.tx1 + margin);
    r.ty1 = std::min(int(std::ceil(ls.height / double(kTileSize))) - 1, r.ty1 + margin);
  }
  return r;
}

QRect SlideView::tileRectLevel(int level, int tx, int ty) const {
  const cv::Size ls = m_slide->levelSize(level);
  const int x = tx * kTileSize, y = ty * kTileSize;
  return QRect(x, y, std::min(kTileSize, ls.width - x), std::min(kTileSize, ls.height - y));
}

QRect SlideView::tileTargetRect(int level, int tx, int ty) const {
  // Round the tile's edges (not its size) so that neighbours share their edges exactly.
  const double ds = m_slide->level(level).downsample;
  const QRect r = tileRectLevel(level, tx, ty);
  const QPointF a = level0ToWidget(QPointF(r.left() * ds, r.top() * ds));
  const QPointF b = level0ToWidget(QPointF((r.left() + r.width()) * ds, (r.top() + r.height()) * ds));
  const int l = int(std::lround(a.x())), t = int(std::lround(a.y()));
  return QRect(l, t, std::max(1, int(std::lround(b.x())) - l), std::max(1, int(std::lround(b.y())) - t));
}

void SlideView::requestTiles() {
  std::vector<TileRequest> wanted;
  m_pending = 0;
  if (!m_slide || width() <= 0 || height() <= 0) {
    m_loader->setWanted({});
    return;
  }
  const int target = currentLevel();
  const int coarsest = m_slide->levelCount() - 1;
  auto add = [&](int level, bool countPending, int margin) {
    const TileRange r = visibleTiles(level, margin);
    const TileRange inner = visibleTiles(level);
    std::vector<TileRequest> part;
    for (int ty = r.ty0; ty <= r.ty1; ++ty) {
      for (int tx = r.tx0; tx <= r.tx1; ++tx) {
        const TileKey key{m_slideId, level, tx, ty};
        const bool isInner = tx >= inner.tx0 && tx <= inner.tx1 && ty >= inner.ty0 && ty <= inner.ty1;
        if (m_cache->contains(key) || (margin > 0 && isInner)) continue;
        if (countPending) ++m_pending;
        const QRect q = tileRectLevel(level, tx, ty);
        part.push_back(TileRequest{key, m_slide, cv::Rect(q.x(), q.y(), q.width(), q.height())});
      }
    }
    // Tiles nearest the middle of the window first.
    const QPointF mid = m_center0 / m_slide->level(level).downsample / double(kTileSize);
    std::sort(part.begin(), part.end(), [&](const TileRequest& p, const TileRequest& q) {
      auto d = [&](const TileKey& k) { return std::hypot(k.tx + 0.5 - mid.x(), k.ty + 0.5 - mid.y()); };
      return d(p.key) < d(q.key);
    });
    wanted.insert(wanted.end(), part.begin(), part.end());
  };
  // The coarsest level is cheap and covers everything while the finer tiles load.
  if (coarsest != target) add(coarsest, false, 0);
  add(target, true, 0);
  // Then a ring of one tile around the window, so that a pan finds its new tiles ready.
  add(target, false, 1);
  m_loader->setWanted(std::move(wanted));
}

void SlideView::onTileLoaded(const TileKey& key, const TilePtr& tile) {
  m_cache->put(key, tile);
  if (!m_slide || key.slide != m_slideId) return;
  const int before = m_pending;
  const TileRange r = visibleTiles(key.level);
  const bool visible = key.tx >= r.tx0 && key.tx <= r.tx1 && key.ty >= r.ty0 && key.ty <= r.ty1;
  if (!visible) return;
  if (key.level == currentLevel()) m_pending = countPending();
  // Only where tiles arrived; partial viewports at most every kPartialRepaintMs, the complete one at once.
  m_dirty += tileTargetRect(key.level, key.tx, key.ty);
  if (m_pending == 0) {
    m_repaintTimer->stop();
    flushDirty();
  } else if (!m_repaintTimer->isActive()) {
    m_repaintTimer->start();
  }
  if (before > 0 && m_pending == 0 && !isVisible() && m_waitingReady) {
    m_waitingReady = false;
    ++m_readyCount;
    Q_EMIT viewportReady(m_changeTimer.nsecsElapsed() / 1e6);
  }
}

int SlideView::countPending() const {
  if (!m_slide) return 0;
  int n = 0;
  const TileRange r = visibleTiles(currentLevel());
  for (int ty = r.ty0; ty <= r.ty1; ++ty)
    for (int tx = r.tx0; tx <= r.tx1; ++tx) n += m_cache->contains(TileKey{m_slideId, r.level, tx, ty}) ? 0 : 1;
  return n;
}

void SlideView::flushDirty() {
  if (!m_dirty.isEmpty()) update(m_dirty);
  m_dirty = QRegion();
}

QRegion SlideView::paintLevel(QPainter& painter, int level, const QRegion& region) {
  QRegion missing;
  const TileRange r = visibleTiles(level);
  for (int ty = r.ty0; ty <= r.ty1; ++ty) {
    for (int tx = r.tx0; tx <= r.tx1; ++tx) {
      const QRect target = tileTargetRect(level, tx, ty);
      const TileKey key{m_slideId, level, tx, ty};
      if (!region.intersects(target)) {  // not repainted now (the rest of the window is kept)
        if (!m_cache->contains(key)) missing += target;
        continue;
      }
      const TilePtr tile = m_cache->get(key);
      if (!tile) {
        missing += target;
        continue;
      }
      painter.drawImage(target, *tile);
    }
  }
  return missing;
}

void SlideView::paintEvent(QPaintEvent* e) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(64, 64, 68));
  if (!m_slide) {
    painter.setPen(QColor(220, 220, 220));
    const QString text =
        m_placeholder.isEmpty() ? tr("Open a folder of slides (Ctrl+O) or drop slides here") : m_placeholder;
    painter.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, text);
    return;
  }
  const QRectF slide0(0, 0, m_slide->levelSize(0).width, m_slide->levelSize(0).height);
  painter.fillRect(level0ToWidget(slide0), Qt::white);
  painter.setRenderHint(QPainter::SmoothPixmapTransform, m_scale < 1.0);
  const int target = currentLevel();
  const QRegion missing = paintLevel(painter, target, e->region());
  // Where the target level has no tile yet: cached coarser tiles, only the coarsest (always
  // requested) and the two levels above the target (drawing every level costs a full paint each).
  if (const QRegion gaps = missing & e->region(); !gaps.isEmpty()) {
    painter.save();
    painter.setClipRegion(gaps);
    const int coarsest = m_slide->levelCount() - 1;
    for (int level = coarsest; level > target; --level)
      if (level == coarsest || level <= target + 2) paintLevel(painter, level, gaps);
    painter.restore();
  }
  if (m_overlay) m_overlay->paintOverlay(painter, *this);
  for (ViewOverlay* o : m_above) o->paintOverlay(painter, *this);
  if (m_scaleBarVisible) paintScaleBar(painter, rect(), scaleBar());
  if (missing.isEmpty() && m_waitingReady) {
    m_waitingReady = false;
    ++m_readyCount;
    Q_EMIT viewportReady(m_changeTimer.nsecsElapsed() / 1e6);
  }
}

void SlideView::resizeEvent(QResizeEvent*) {
  if (m_fitMode) {
    fitToWindow();
  } else {
    setView(m_center0, m_scale);
  }
}

void SlideView::wheelEvent(QWheelEvent* e) {
  const double notches = e->angleDelta().y() / 120.0;
  if (notches != 0) zoomBy(std::pow(kZoomStep, notches), e->position());
  e->accept();
}

}  // namespace wsi::ui
