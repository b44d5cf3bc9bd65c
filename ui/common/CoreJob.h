#pragma once
// The one worker-thread pattern of the GUI: run a core call that takes a Progress& on its own
// thread, forward its progress (throttled, queued) and hand its result back on the GUI thread.
//   start(work, onResult): work(Progress&) -> R runs on a new QThread; when it returns, onResult(R)
//   runs on this object's thread and finished() follows. A thrown wsi::Cancelled ends in
//   cancelled(), any other exception in failed(message) (what(), or a translated "unknown
//   error"): no exception leaves the thread. Exactly one of finished / failed / cancelled per
//   successful start(), always after the thread has ended, so the handler may start() again.
// cancel() sets the CancelToken the work's Progress checks. The destructor cancels and waits for
// the thread (so the work must check its Progress); nothing is delivered after it.
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include <QObject>
#include <QString>

#include "core/common/Progress.h"

class QThread;

namespace wsi::ui {

class QtProgressSink;

// How a call ended, for work that reports errors in its own result instead of throwing.
struct CaughtOutcome {
  bool cancelled = false;  // it threw wsi::Cancelled
  bool failed = false;     // it threw anything else
  QString message;         // what() of the exception, or "unknown error" (translated)
};

// The text of a core error for a person: "FILE: reason" (the "io:"/"usage:" stage word dropped).
QString userMessage(const std::exception& e);
// Only the reason of a core error ("not a slide or image"), for a message that names the file itself.
QString errorReason(const std::exception& e);

// Runs f() and catches everything it throws (the message through userMessage). Any thread.
CaughtOutcome runCaught(const std::function<void()>& f);

class CoreJob : public QObject {
  Q_OBJECT
 public:
  explicit CoreJob(const QString& threadName, QObject* parent = nullptr);
  ~CoreJob() override;  // cancels a running job and waits for its thread

  // When on, a run whose token was cancelled ends in cancelled() even when the work returned
  // normally (a result finished after the user pressed Cancel is dropped). Off by default.
  void setCancelWins(bool on) { m_cancelWins = on; }

  // False (and nothing happens) while a job runs. `work` is moved to the worker thread: capture
  // values, never widgets. `onResult` gets the work's return value on this object's thread.
  template <class Work, class OnResult>
  bool start(Work work, OnResult onResult) {
    using Result = std::invoke_result_t<Work&, Progress&>;
    auto value = std::make_shared<std::optional<Result>>();
    return startErased([work = std::move(work), value](Progress& p) mutable { value->emplace(work(p)); },
                       [value, onResult = std::move(onResult)]() mutable { onResult(std::move(**value)); });
  }
  void cancel();
  bool isRunning() const { return m_thread != nullptr; }

 Q_SIGNALS:
  void progress(wsi::ProgressStage stage, int done, int total, const QString& detail);
  void finished();  // after onResult
  void failed(const QString& message);
  void cancelled();

 private:
  bool startErased(std::function<void(Progress&)> work, std::function<void()> deliver);
  void end(const CaughtOutcome& outcome, const std::function<void()>& deliver);

  QThread* m_thread = nullptr;
  std::shared_ptr<CancelToken> m_cancel;
  QtProgressSink* m_sink;
  QString m_threadName;
  bool m_cancelWins = false;
};

}  // namespace wsi::ui
