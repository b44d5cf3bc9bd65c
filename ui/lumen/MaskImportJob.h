#pragma once
// Lumen masks drawn elsewhere, imported for the session's result on a worker thread (a CoreJob):
// per ROI, core/lumen matches the files to the sections (a folder and a name pattern or their
// order, or a list of files in section order) and warps them into the registered ROI frame. The
// report is the one `wsistack-cli lumen --import-masks` prints.
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "core/lumen/MaskImport.h"
#include "core/register/StackRegistrar.h"
#include "ui/session/SessionTypes.h"

namespace wsi::ui {

class CoreJob;

struct MaskImportRequest {
  std::shared_ptr<const StackRegistration> registration;
  QString folder;     // either a folder (with params.pattern, or "order") …
  QStringList files;  // … or the files, one per section in stack order
  MaskImportParams params;
  QString roi;  // empty: every ROI of the registration
};

struct MaskImportOutcome {
  std::shared_ptr<const StackRegistration> registration;  // what the masks were imported for
  std::vector<LumenEntry> lumen;                          // one per imported ROI (origin Imported, notes per section)
  QString report;                                         // per ROI: one line per section, then the unused files
  QString error;                                          // empty when every ROI was imported
  bool cancelled = false;
};

// The match of `files` to `slides` by position: file k for section k.
MaskImportReport matchFilesInOrder(const std::vector<std::string>& slides, const QStringList& files);
// The work itself (any thread; throws like core: IoError for an unreadable or misfitting file).
MaskImportOutcome importLumenMasks(const MaskImportRequest& request, Progress& progress);

class MaskImportJob : public QObject {
  Q_OBJECT
 public:
  explicit MaskImportJob(QObject* parent = nullptr);
  ~MaskImportJob() override;

  bool start(MaskImportRequest request);  // false while one runs
  void cancel();
  bool isRunning() const;

 Q_SIGNALS:
  void finished(const std::shared_ptr<const MaskImportOutcome>& outcome);  // also after an error or a cancel

 private:
  CoreJob* m_job;
};

}  // namespace wsi::ui
