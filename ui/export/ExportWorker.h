#pragma once
// Runs wsi::runExport on its own thread (a CoreJob): throttled progress queued to the GUI thread,
// cancel() through the core CancelToken, and exactly one of finished / failed / cancelled after
// every successful start(), on the GUI thread. No exception leaves the thread.
#include <memory>
#include <string>

#include <QObject>
#include <QString>
#include <QStringList>

#include "core/common/Progress.h"
#include "core/export/Export.h"

namespace wsi::ui {

class CoreJob;

class ExportWorker : public QObject {
  Q_OBJECT
 public:
  explicit ExportWorker(QObject* parent = nullptr);
  ~ExportWorker() override;  // cancels a running export (which then removes its files) and waits

  // False while an export runs.
  bool start(std::shared_ptr<const ExportInput> input, ExportParams params, std::string outDir);
  void cancel();
  bool isRunning() const;

 Q_SIGNALS:
  void progress(wsi::ProgressStage stage, int done, int total, const QString& detail);
  void finished(const QStringList& files, const QStringList& warnings, double seconds);
  void failed(const QString& message);
  void cancelled();

 private:
  CoreJob* m_job;
};

}  // namespace wsi::ui
