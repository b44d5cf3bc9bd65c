#include "ui/export/ExportWorker.h"

#include <QThread>

#include "ui/register/QtProgressSink.h"

namespace wsi::ui {

struct ExportWorker::Outcome {
  ExportResult result;
  QString error;
  bool cancelled = false;
};

ExportWorker::ExportWorker(QObject* parent) : QObject(parent), m_sink(new QtProgressSink(100, this)) {
  connect(m_sink, &QtProgressSink::progress, this, &ExportWorker::progress);
}

ExportWorker::~ExportWorker() {
  if (!m_thread) return;
  m_cancel->cancel();
  m_thread->wait();
  delete m_thread;
}

bool ExportWorker::start(std::shared_ptr<const ExportInput> input, ExportParams params, std::string outDir) {
  if (m_thread || !input) return false;
  m_cancel = std::make_shared<CancelToken>();
  m_sink->reset();
  auto job = [this, cancel = m_cancel, sink = m_sink, input = std::move(input), params = std::move(params),
              outDir = std::move(outDir)]() {
    auto outcome = std::make_shared<Outcome>();
    try {
      Progress progress(sink, cancel.get());
      outcome->result = runExport(*input, params, outDir, progress);
    } catch (const Cancelled&) {
      outcome->cancelled = true;
    } catch (const std::exception& e) {
      outcome->error = QString::fromStdString(e.what());
    } catch (...) {
      outcome->error = tr("unknown error");
    }
    QMetaObject::invokeMethod(this, [this, outcome] { deliver(outcome); }, Qt::QueuedConnection);
  };
  m_thread = QThread::create(std::move(job));
  m_thread->setObjectName(QStringLiteral("export"));
  m_thread->start();
  return true;
}

void ExportWorker::cancel() {
  if (m_cancel) m_cancel->cancel();
}

void ExportWorker::deliver(const std::shared_ptr<Outcome>& outcome) {
  m_thread->wait();
  delete m_thread;
  m_thread = nullptr;
  if (outcome->cancelled) {
    emit cancelled();
  } else if (!outcome->error.isEmpty()) {
    emit failed(outcome->error);
  } else {
    QStringList files, warnings;
    for (const auto& f : outcome->result.files) files << QString::fromStdString(f);
    for (const auto& w : outcome->result.warnings) warnings << QString::fromStdString(w);
    emit finished(files, warnings, outcome->result.seconds);
  }
}

}  // namespace wsi::ui
