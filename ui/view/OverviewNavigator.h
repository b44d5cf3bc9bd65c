#pragma once
// The overview navigator in the slide view's top-right corner (as in QuPath, ASAP, NDP.view): the
// whole slide as a thumbnail (read off the GUI thread) with the part the view shows framed in red;
// a click or a drag there moves the view. Hidden while the whole slide is in view anyway.
#include <QImage>
#include <QThreadPool>
#include <QWidget>

#include "core/io/SlideSource.h"

namespace wsi::ui {

class SlideView;

class OverviewNavigator : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kSide = 200;  // the longer side, px

  explicit OverviewNavigator(SlideView* view);
  ~OverviewNavigator() override;

  void setEnabledByUser(bool on);  // View ▸ Overview
  bool isEnabledByUser() const { return m_wanted; }
  bool hasThumbnail() const { return !m_thumb.isNull(); }
  // The frame of the view's visible part, in this widget's px.
  QRectF viewportFrame() const;
  // Centres the view on the slide point under this widget's `pos`.
  void centreAt(QPointF pos);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void onSlide();
  void place();
  QRectF imageRect() const;  // where the thumbnail is drawn

  SlideView* m_view;
  SlidePtr m_slide;
  QImage m_thumb;
  QThreadPool m_pool;
  int m_generation = 0;
  bool m_wanted = true;
};

}  // namespace wsi::ui
