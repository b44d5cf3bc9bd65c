#pragma once
// A small pool of threads reading tiles through SlideSource::readRegion off the GUI thread.
// The wanted set is replaced as a whole whenever the view moves (stale requests are dropped),
// and the most recently requested tiles are served first. Results come back on the GUI thread
// through tileLoaded(); a failed read delivers a grey tile and the error through tileFailed().
#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "core/io/SlideSource.h"
#include "ui/view/TileCache.h"

namespace wsi::ui {

struct TileRequest {
  TileKey key;
  SlidePtr slide;      // keeps the slide open while the read runs
  cv::Rect rectLevel;  // in the level's own coordinates
};

class TileLoader : public QObject {
  Q_OBJECT
 public:
  explicit TileLoader(int threads = 2, QObject* parent = nullptr);
  ~TileLoader() override;

  // Replaces every queued request by `requests`; the first is served first. Reads already
  // running finish and are still delivered. GUI thread.
  void setWanted(std::vector<TileRequest> requests);
  bool isQueued(const TileKey& key) const;
  bool isRunning(const TileKey& key) const;
  int queued() const;

  // Converts an RGB CV_8UC3 image (R,G,B order) into a QImage ready to paint (deep copy).
  static QImage toQImage(const cv::Mat& rgb);

 Q_SIGNALS:
  void tileLoaded(wsi::ui::TileKey key, wsi::ui::TilePtr tile);
  void tileFailed(wsi::ui::TileKey key, QString message);

 private:
  void run();
  void deliver(const TileKey& key, TilePtr tile, const QString& error);

  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::deque<TileRequest> m_queue;
  std::vector<TileKey> m_running;
  bool m_stop = false;
  std::vector<std::thread> m_threads;
};

}  // namespace wsi::ui

Q_DECLARE_METATYPE(wsi::ui::TileKey)
Q_DECLARE_METATYPE(wsi::ui::TilePtr)
