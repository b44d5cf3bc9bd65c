#pragma once
// Outlines of lumen masks as polygons (mask px), computed off the GUI thread and cached per mask
// buffer (masks are immutable once published, see MaskEditor).
#include <QObject>
#include <QPolygonF>
#include <QVector>
#include <map>

#include <opencv2/core.hpp>

namespace wsi::ui {

// Outer and hole boundaries of a CV_8UC1 mask (non-zero = inside).
QVector<QPolygonF> maskContours(const cv::Mat& mask);

class ContourCache : public QObject {
  Q_OBJECT
 public:
  explicit ContourCache(QObject* parent = nullptr) : QObject(parent) {}
  // The outlines of `mask` if known; otherwise starts computing them (ready() follows) and
  // returns null. An empty mask has no outlines (an empty vector, never null).
  const QVector<QPolygonF>* get(const cv::Mat& mask);
  void clear() { m_entries.clear(); }
  // Forgets `mask` (its pixels were changed in place).
  void invalidate(const cv::Mat& mask) { m_entries.erase(mask.data); }

 Q_SIGNALS:
  void ready();

 private:
  struct Entry {
    cv::Mat mask;  // keeps the buffer (and so the key) alive
    QVector<QPolygonF> contours;
    bool done = false;
    int use = 0;
    int ticket = 0;
  };
  std::map<const uchar*, Entry> m_entries;
  int m_clock = 0;
  int m_tickets = 0;
  static const QVector<QPolygonF> kNone;
};

}  // namespace wsi::ui
