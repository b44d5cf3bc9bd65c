#include "ui/export/ExportWorker.h"

#include "ui/common/CoreJob.h"

namespace wsi::ui {

ExportWorker::ExportWorker(QObject* parent) : QObject(parent), m_job(new CoreJob(QStringLiteral("export"), this)) {
  connect(m_job, &CoreJob::progress, this, &ExportWorker::progress);
  connect(m_job, &CoreJob::failed, this, &ExportWorker::failed);
  connect(m_job, &CoreJob::cancelled, this, &ExportWorker::cancelled);
}

ExportWorker::~ExportWorker() = default;  // m_job cancels (the export then removes its files) and waits

bool ExportWorker::isRunning() const { return m_job->isRunning(); }

bool ExportWorker::start(std::shared_ptr<const ExportInput> input, ExportParams params, std::string outDir) {
  if (m_job->isRunning() || !input) return false;
  auto work = [input = std::move(input), params = std::move(params), outDir = std::move(outDir)](Progress& progress) {
    return runExport(*input, params, outDir, progress);
  };
  return m_job->start(std::move(work), [this](const ExportResult& result) {
    QStringList files, warnings;
    for (const auto& f : result.files) files << QString::fromStdString(f);
    for (const auto& w : result.warnings) warnings << QString::fromStdString(w);
    Q_EMIT finished(files, warnings, result.seconds);
  });
}

void ExportWorker::cancel() { m_job->cancel(); }

}  // namespace wsi::ui
