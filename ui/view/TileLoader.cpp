#include "ui/view/TileLoader.h"

#include <QMetaObject>
#include <algorithm>
#include <exception>

namespace wsi::ui {

TileLoader::TileLoader(int threads, QObject* parent) : QObject(parent) {
  qRegisterMetaType<TileKey>();
  qRegisterMetaType<TilePtr>();
  for (int i = 0; i < std::max(1, threads); ++i) m_threads.emplace_back([this] { run(); });
}

TileLoader::~TileLoader() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
    m_queue.clear();
  }
  m_wake.notify_all();
  for (auto& t : m_threads) t.join();
}

void TileLoader::setWanted(std::vector<TileRequest> requests) {
  {
    std::lock_guard lock(m_mutex);
    m_queue.clear();
    for (auto& r : requests) {
      if (std::find(m_running.begin(), m_running.end(), r.key) == m_running.end()) m_queue.push_back(std::move(r));
    }
  }
  m_wake.notify_all();
}

bool TileLoader::isQueued(const TileKey& key) const {
  std::lock_guard lock(m_mutex);
  return std::any_of(m_queue.begin(), m_queue.end(), [&](const TileRequest& r) { return r.key == key; });
}

bool TileLoader::isRunning(const TileKey& key) const {
  std::lock_guard lock(m_mutex);
  return std::find(m_running.begin(), m_running.end(), key) != m_running.end();
}

int TileLoader::queued() const {
  std::lock_guard lock(m_mutex);
  return static_cast<int>(m_queue.size());
}

QImage TileLoader::toQImage(const cv::Mat& rgb) {
  if (rgb.empty() || rgb.type() != CV_8UC3) return {};
  // Wrap the Mat rows (RGB888 is R,G,B byte order, as readRegion returns) and convert to RGB32,
  // the format QPainter draws fastest; convertToFormat makes the deep copy.
  const QImage wrapped(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step), QImage::Format_RGB888);
  return wrapped.convertToFormat(QImage::Format_RGB32);
}

void TileLoader::run() {
  for (;;) {
    TileRequest req;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [this] { return m_stop || !m_queue.empty(); });
      if (m_stop) return;
      req = std::move(m_queue.front());
      m_queue.pop_front();
      m_running.push_back(req.key);
    }
    TilePtr tile;
    QString error;
    try {
      const cv::Mat rgb = req.slide->readRegion(req.key.level, req.rectLevel);
      tile = std::make_shared<const QImage>(toQImage(rgb));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    } catch (...) {
      error = tr("unknown error");
    }
    if (!error.isEmpty()) {
      QImage grey(std::max(1, req.rectLevel.width), std::max(1, req.rectLevel.height), QImage::Format_RGB32);
      grey.fill(QColor(200, 200, 200));
      tile = std::make_shared<const QImage>(std::move(grey));
    }
    deliver(req.key, std::move(tile), error);
  }
}

void TileLoader::deliver(const TileKey& key, TilePtr tile, const QString& error) {
  // Posted to the GUI thread; the destructor joins the workers before this object dies, and Qt
  // drops events still queued for a deleted receiver.
  QMetaObject::invokeMethod(
      this,
      [this, key, tile = std::move(tile), error] {
        {
          std::lock_guard lock(m_mutex);
          auto it = std::find(m_running.begin(), m_running.end(), key);
          if (it != m_running.end()) m_running.erase(it);
        }
        if (!error.isEmpty()) Q_EMIT tileFailed(key, error);
        Q_EMIT tileLoaded(key, tile);
      },
      Qt::QueuedConnection);
}

}  // namespace wsi::ui
