#pragma once
// The main slide view: paints one slide from its pyramid with tiles read off the GUI thread.
// Transform: widget = (level0 - center0) * scale + widgetCentre, scale = widget px per level-0 px.
// The pyramid level is the coarsest one whose downsample does not exceed 1.4/scale (tiles drawn at
// most 1.4x enlarged, so a viewport needs fewer reads); coarser cached tiles are drawn scaled
// underneath while the finer ones load.
#include <QElapsedTimer>
#include <QPointF>
#include <QRectF>
#include <QRegion>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/io/SlideSource.h"
#include "ui/view/TileCache.h"

class QTimer;

namespace wsi::ui {

class OverviewNavigator;
class TileLoader;
class ViewOverlay;
struct ScaleBar;

class SlideView : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kTileSize = 256;

  explicit SlideView(QWidget* parent = nullptr);
  ~SlideView() override;

  // Shows `slide` (null: nothing). With keepView the centre and zoom stay (flipping through a
  // stack of similar sections); otherwise the slide is fitted to the window.
  void setSlide(SlidePtr slide, bool keepView = false);
  const SlidePtr& slide() const { return m_slide; }
  void setOverlay(ViewOverlay* overlay);
  // A further overlay drawn above the first, and asked for the mouse before it (e.g. the vessel
  // suggestions over the ROI tool). Not owned; removeOverlay before it is destroyed.
  void addOverlay(ViewOverlay* overlay);
  void removeOverlay(ViewOverlay* overlay);
  // Text shown instead of a slide (empty: the default hint to open a stack).
  void setPlaceholderText(const QString& text);

  double scale() const { return m_scale; }
  QPointF center0() const { return m_center0; }
  QPointF widgetToLevel0(QPointF widget) const;
  QPointF level0ToWidget(QPointF level0) const;
  QRectF level0ToWidget(const QRectF& rect0) const;
  double fitScale() const;
  double minScale() const;
  double maxScale() const;
  int currentLevel() const;

  void setView(QPointF center0, double scale);
  void zoomBy(double factor, QPointF anchorWidget);
  void zoomIn();
  void zoomOut();
  void actualSize();
  void fitToWindow();
  void panBy(QPointF deltaWidget);

  // Viewer conventions: a scale bar bottom left (µm when the slide knows its µm per pixel), an
  // overview navigator top right (ui/view/OverviewNavigator.h).
  void setScaleBarVisible(bool on);
  bool scaleBarVisible() const { return m_scaleBarVisible; }
  ScaleBar scaleBar() const;
  OverviewNavigator* navigator() const { return m_navigator; }

  // Visible tiles of the current level not yet in the cache (0: the viewport is complete).
  int pendingTiles() const { return m_pending; }
  // How many times the viewport became complete after a change (for tests and benchmarks).
  quint64 viewportsReady() const { return m_readyCount; }
  const TileCache& cache() const { return *m_cache; }
  // Drops every cached tile and every pending request (the stack was closed or replaced).
  void clearTiles();
  std::uint64_t slideId() const { return m_slideId; }  // the tiles' key (TileCache.h, SlideIds)

 Q_SIGNALS:
  void viewChanged();
  void cursorMoved(QPointF level0, bool insideSlide);
  // Every visible tile of the current level has been painted; `ms` since the latest view change.
  void viewportReady(double ms);
  void tileError(QString message);

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void keyReleaseEvent(QKeyEvent*) override;

 private:
  struct TileRange {
    int level = 0;
    int tx0 = 0, ty0 = 0, tx1 = -1, ty1 = -1;  // inclusive
  };
  TileRange visibleTiles(int level, int margin = 0) const;  // margin: extra tiles on each side
  QRect tileRectLevel(int level, int tx, int ty) const;
  QRect tileTargetRect(int level, int tx, int ty) const;
  // Draws the cached tiles of `level` that meet `region`; returns where visible tiles are missing.
  QRegion paintLevel(QPainter& painter, int level, const QRegion& region);
  void flushDirty();
  int countPending() const;
  void requestTiles();
  void viewModified();
  void onTileLoaded(const TileKey& key, const TilePtr& tile);
  QPointF clampCenter(QPointF c, double scale) const;

  SlidePtr m_slide;
  SlideIds m_ids;
  std::uint64_t m_slideId = 0;  // m_ids.idOf(m_slide): the tiles' key
  std::unique_ptr<TileCache> m_cache;
  TileLoader* m_loader = nullptr;
  QTimer* m_repaintTimer = nullptr;
  QRegion m_dirty;  // where tiles arrived since the last repaint
  ViewOverlay* m_overlay = nullptr;
  std::vector<ViewOverlay*> m_above;  // addOverlay's, bottom to top
  QPointF m_center0;
  double m_scale = 1.0;
  bool m_fitMode = true;
  int m_pending = 0;
  bool m_waitingReady = false;
  quint64 m_readyCount = 0;
  QElapsedTimer m_changeTimer;
  bool m_panning = false;
  bool m_spaceHeld = false;
  QPointF m_lastPan;
  bool m_errorShown = false;
  QString m_placeholder;
  bool m_scaleBarVisible = true;
  OverviewNavigator* m_navigator = nullptr;
};

}  // namespace wsi::ui
