#include "ui/common/CoreJob.h"

#include <exception>

#include <QThread>

#include "core/common/Error.h"
#include "ui/common/QtProgressSink.h"

namespace wsi::ui {

QString userMessage(const std::exception& e) {
  // Core's "io: FILE: reason" / "usage: SUBJECT: reason" without the stage word meant for logs.
  if (const auto* err = dynamic_cast<const Error*>(&e)) {
    const QString reason = QString::fromStdString(err->reason());
    if (err->subject().empty()) return reason;
    return CoreJob::tr("%1: %2").arg(QString::fromStdString(err->subject()), reason);
  }
  return QString::fromStdString(e.what());
}

QString errorReason(const std::exception& e) {
  if (const auto* err = dynamic_cast<const Error*>(&e)) return QString::fromStdString(err->reason());
  return QString::fromStdString(e.what());
}

CaughtOutcome runCaught(const std::function<void()>& f) {
  CaughtOutcome out;
  try {
    f();
  } catch (const Cancelled&) {
    out.cancelled = true;
  } catch (const Error& e) {
    out.failed = true;
    out.message = userMessage(e);
  } catch (const std::exception& e) {
    out.failed = true;
    out.message = QString::fromStdString(e.what());
  } catch (...) {
    out.failed = true;
  }
  if (out.failed && out.message.isEmpty()) out.message = CoreJob::tr("unknown error");
  return out;
}

CoreJob::CoreJob(const QString& threadName, QObject* parent)
    : QObject(parent), m_sink(new QtProgressSink(100, this)), m_threadName(threadName) {
  connect(m_sink, &QtProgressSink::progress, this, &CoreJob::progress);
}

CoreJob::~CoreJob() {
  if (!m_thread) return;
  m_cancel->cancel();
  m_thread->wait();  // the queued delivery to this object is dropped with it
  delete m_thread;
}

bool CoreJob::startErased(std::function<void(Progress&)> work, std::function<void()> deliver) {
  if (m_thread) return false;
  m_cancel = std::make_shared<CancelToken>();
  m_sink->reset();
  auto run = [this, cancel = m_cancel, sink = m_sink, work = std::move(work), deliver = std::move(deliver)]() {
    const CaughtOutcome outcome = runCaught([&] {
      Progress progress(sink, cancel.get());
      work(progress);
    });
    QMetaObject::invokeMethod(
        this, [this, outcome, deliver] { end(outcome, deliver); }, Qt::QueuedConnection);
  };
  m_thread = QThread::create(std::move(run));
  m_thread->setObjectName(m_threadName);
  m_thread->start();
  return true;
}

void CoreJob::cancel() {
  if (m_cancel) m_cancel->cancel();
}

void CoreJob::end(const CaughtOutcome& outcome, const std::function<void()>& deliver) {
  m_thread->wait();  // the job has returned; this only joins
  delete m_thread;
  m_thread = nullptr;
  if (outcome.cancelled || (m_cancelWins && m_cancel->cancelled() && !outcome.failed)) {
    Q_EMIT cancelled();
  } else if (outcome.failed) {
    Q_EMIT failed(outcome.message);
  } else {
    deliver();
    Q_EMIT finished();
  }
}

}  // namespace wsi::ui
