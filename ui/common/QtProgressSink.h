#pragma once
// The Qt implementation of core's ProgressSink: report() is called on the worker thread, throttled,
// and re-emitted as a signal that reaches GUI-thread receivers queued.
#include <chrono>
#include <mutex>
#include <string>

#include <QObject>
#include <QString>

#include "core/common/Progress.h"

namespace wsi::ui {

class QtProgressSink : public QObject, public ProgressSink {
  Q_OBJECT
 public:
  explicit QtProgressSink(int minIntervalMs = 100, QObject* parent = nullptr);
  // Forget the throttle state; call before a new run (not while one is reporting).
  void reset();
  // Any worker thread (serialised by a mutex). Passes the first report, every stage change, the last unit of a stage
  // and at most one report per interval otherwise.
  void report(ProgressStage stage, int done, int total, const std::string& detail) override;

 Q_SIGNALS:
  void progress(wsi::ProgressStage stage, int done, int total, const QString& detail);

 private:
  std::mutex m_mutex;
  std::chrono::milliseconds m_interval;
  std::chrono::steady_clock::time_point m_last{};
  ProgressStage m_lastStage{};
  bool m_any = false;
};

}  // namespace wsi::ui
