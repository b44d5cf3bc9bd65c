#pragma once
// Renders the sections of a CheckFrame (every section warped into the reference frame with
// renderWarped) off the GUI thread: a private pool of two workers, the newest request first,
// queued requests that are no longer wanted dropped, results kept as shared immutable QImages in
// a small cache bounded in bytes. Only the GUI thread calls the public functions.
#include <QImage>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <deque>
#include <list>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "ui/check/CheckFrame.h"

namespace wsi::ui {

class SlidePool;

struct RenderedSection {
  std::shared_ptr<const QImage> image;  // null on error
  QString error;
  double milliseconds = 0;  // time spent in the worker
};

class SectionRenderer : public QObject {
  Q_OBJECT
 public:
  explicit SectionRenderer(QObject* parent = nullptr);
  ~SectionRenderer() override;

  // A new frame: the cache and the queue are cleared; running jobs finish and are ignored.
  void setFrame(std::shared_ptr<const CheckFrame> frame);
  const std::shared_ptr<const CheckFrame>& frame() const { return m_frame; }
  // The sections wanted now, most important first. Queued sections not in the list are dropped.
  void request(const std::vector<int>& sections);
  // The cached result of `section` (null image and empty error: not rendered yet).
  RenderedSection result(int section) const;
  bool idle() const { return m_queue.empty() && m_running.empty(); }
  double lastMilliseconds() const { return m_lastMs; }
  void setCacheBytes(qint64 bytes) { m_cacheBytes = bytes; }
  // µm per level-0 px of an already opened slide (0 when unknown or not opened yet).
  double mppX(const std::string& path) const;
  double mppY(const std::string& path) const;

 Q_SIGNALS:
  void sectionReady(int section);

 private:
  void startJobs();
  void onFinished(int generation, int section, const RenderedSection& result);
  void insert(int section, const RenderedSection& result);

  QThreadPool m_pool;
  std::shared_ptr<SlidePool> m_slides;
  std::shared_ptr<const CheckFrame> m_frame;
  int m_generation = 0;
  std::deque<int> m_queue;
  std::set<int> m_running;  // sections of the current generation being rendered
  int m_inFlight = 0;       // jobs of any generation in the pool
  std::map<int, RenderedSection> m_cache;
  std::list<int> m_lru;  // most recently used first
  qint64 m_cacheBytes = qint64(256) << 20;
  double m_lastMs = 0;
};

}  // namespace wsi::ui
