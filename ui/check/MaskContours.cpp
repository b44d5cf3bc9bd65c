#include "ui/check/MaskContours.h"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include <opencv2/imgproc.hpp>

namespace wsi::ui {

const QVector<QPolygonF> ContourCache::kNone;

QVector<QPolygonF> maskContours(const cv::Mat& mask) {
  QVector<QPolygonF> out;
  if (mask.empty()) return out;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  out.reserve(static_cast<qsizetype>(contours.size()));
  for (const auto& c : contours) {
    QPolygonF poly;
    poly.reserve(static_cast<qsizetype>(c.size()));
    // Pixel centres: mask px (x, y) covers [x, x+1) in mask coordinates.
    for (const cv::Point& p : c) poly.append(QPointF(p.x + 0.5, p.y + 0.5));
    out.append(poly);
  }
  return out;
}

const QVector<QPolygonF>* ContourCache::get(const cv::Mat& mask) {
  if (mask.empty()) return &kNone;
  auto it = m_entries.find(mask.data);
  if (it != m_entries.end() && it->second.mask.size() == mask.size()) {
    it->second.use = ++m_clock;
    return it->second.done ? &it->second.contours : nullptr;
  }
  if (m_entries.size() >= 64) {  // drop the least recently used finished entry
    auto oldest = m_entries.end();
    for (auto e = m_entries.begin(); e != m_entries.end(); ++e)
      if (e->second.done && (oldest == m_entries.end() || e->second.use < oldest->second.use)) oldest = e;
    if (oldest != m_entries.end()) m_entries.erase(oldest);
  }
  Entry& entry = m_entries[mask.data];
  entry = Entry{mask, {}, false, ++m_clock, ++m_tickets};
  auto* watcher = new QFutureWatcher<QVector<QPolygonF>>(this);
  const uchar* key = mask.data;
  const int ticket = entry.ticket;
  connect(watcher, &QFutureWatcher<QVector<QPolygonF>>::finished, this, [this, watcher, key, ticket] {
    auto e = m_entries.find(key);
    if (e != m_entries.end() && e->second.ticket == ticket) {
      e->second.contours = watcher->result();
      e->second.done = true;
      Q_EMIT ready();
    }
    watcher->deleteLater();
  });
  watcher->setFuture(QtConcurrent::run(maskContours, mask));
  return nullptr;
}

}  // namespace wsi::ui
