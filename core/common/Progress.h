#pragma once
// One small interface for progress and cancellation, with a console implementation here and a
// Qt one in ui/. Core functions take a Progress& and call check() between tiles, levels, slices.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "core/common/Error.h"

namespace wsi {

class CancelToken {
 public:
  void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> m_cancelled{false};
};

// Sinks may be called from several worker threads at once and must be thread-safe.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // `done` of `total` units of `stage` are finished; `detail` names the current item (slice, level).
  virtual void report(const std::string& stage, int done, int total, const std::string& detail) = 0;
};

class Progress {
 public:
  Progress() = default;
  Progress(ProgressSink* sink, const CancelToken* cancel) : m_sink(sink), m_cancel(cancel) {}

  // A do-nothing progress for callers that need none.
  static Progress& none() {
    static Progress p;
    return p;
  }

  bool cancelled() const { return m_cancel && m_cancel->cancelled(); }
  void check() const {
    if (cancelled()) throw Cancelled();
  }
  void report(const std::string& stage, int done, int total, const std::string& detail = {}) const {
    check();
    if (m_sink) m_sink->report(stage, done, total, detail);
  }

 private:
  ProgressSink* m_sink = nullptr;
  const CancelToken* m_cancel = nullptr;
};

// Prints "stage: done/total detail" lines to stderr, throttled; used by the CLI.
class ConsoleProgress : public ProgressSink {
 public:
  explicit ConsoleProgress(bool quiet = false) : m_quiet(quiet) {}
  void report(const std::string& stage, int done, int total, const std::string& detail) override;

 private:
  bool m_quiet;
  std::mutex m_mutex;
  std::string m_lastStage;
  double m_lastTime = 0;
};

}  // namespace wsi
