#include "ui/lumen/MaskImportJob.h"

#include <QFileInfo>
#include <algorithm>

#include "core/common/Progress.h"
#include "core/common/Validate.h"
#include "core/lumen/RoiFrame.h"
#include "ui/common/CoreJob.h"

namespace wsi::ui {
namespace {

std::vector<std::string> notesOf(const MaskImportReport& report) {
  std::vector<std::string> out;
  for (const MaskMatch& m : report.sections)
    out.push_back(m.maskFile.empty()
                      ? m.note
                      : QFileInfo(QString::fromStdString(m.maskFile)).fileName().toStdString() + ": " + m.note);
  return out;
}

}  // namespace

MaskImportReport matchFilesInOrder(const std::vector<std::string>& slides, const QStringList& files) {
  MaskImportReport report;
  for (size_t k = 0; k < slides.size(); ++k) {
    MaskMatch m;
    m.section = int(k);
    m.slide = slides[k];
    if (k < size_t(files.size())) {
      m.maskFile = files[qsizetype(k)].toStdString();
      m.note = "matched";
    } else {
      m.note = "no file (only " + std::to_string(files.size()) + " file(s) chosen)";
    }
    report.sections.push_back(std::move(m));
  }
  for (qsizetype i = qsizetype(slides.size()); i < files.size(); ++i)
    report.unusedFiles.push_back(files[i].toStdString());
  return report;
}

MaskImportOutcome importLumenMasks(const MaskImportRequest& request, Progress& progress) {
  check::throwIfInvalid(request.params.validate(), "mask import options");
  MaskImportOutcome out;
  out.registration = request.registration;
  const StackRegistration& reg = *request.registration;
  const int total = int(reg.rois.size());
  std::vector<std::string> unusedByAll;  // files no imported ROI took (a {roi} pattern leaves the others' to them)
  bool first = true;
  for (int r = 0; r < total; ++r) {
    const RoiSpec& roi = reg.rois[size_t(r)];
    if (!request.roi.isEmpty() && request.roi.toStdString() != roi.name) continue;
    progress.report(ProgressStage::Import, r, total, roi.name);
    const RoiFrame frame = roiFrame(reg, r, 0);  // the automatic mask size, as Segment lumen uses
    MaskImportReport report = request.files.isEmpty()
                                  ? matchMaskFiles(frame.files, request.folder.toStdString(), request.params, roi.name)
                                  : matchFilesInOrder(frame.files, request.files);
    LumenEntry entry;
    entry.masks = importMasks(frame, report, request.params);
    if (first) unusedByAll = report.unusedFiles;
    else
      unusedByAll.erase(std::remove_if(unusedByAll.begin(), unusedByAll.end(),
                                       [&](const std::string& f) {
                                         return std::find(report.unusedFiles.begin(), report.unusedFiles.end(), f) ==
                                                report.unusedFiles.end();
                                       }),
                        unusedByAll.end());
    first = false;
    report.unusedFiles.clear();  // listed once below
    entry.origin = MaskOrigin::Imported;
    entry.notes = notesOf(report);
    out.report +=
        QStringLiteral("ROI %1: %2").arg(QString::fromStdString(roi.name), QString::fromStdString(report.text()));
    out.lumen.push_back(std::move(entry));
    progress.check();
  }
  for (const std::string& f : unusedByAll)
    out.report += QStringLiteral("  unused: %1\n").arg(QFileInfo(QString::fromStdString(f)).fileName());
  progress.report(ProgressStage::Import, total, total);
  return out;
}

MaskImportJob::MaskImportJob(QObject* parent)
    : QObject(parent), m_job(new CoreJob(QStringLiteral("mask import"), this)) {
  m_job->setCancelWins(true);
  connect(m_job, &CoreJob::failed, this, [this](const QString& message) {
    auto o = std::make_shared<MaskImportOutcome>();
    o->error = message;
    Q_EMIT finished(o);
  });
  connect(m_job, &CoreJob::cancelled, this, [this] {
    auto o = std::make_shared<MaskImportOutcome>();
    o->cancelled = true;
    Q_EMIT finished(o);
  });
}

MaskImportJob::~MaskImportJob() = default;

bool MaskImportJob::start(MaskImportRequest request) {
  if (!request.registration) return false;
  return m_job->start([request = std::move(request)](Progress& p) { return importLumenMasks(request, p); },
                      [this](MaskImportOutcome outcome) {
                        Q_EMIT finished(std::make_shared<const MaskImportOutcome>(std::move(outcome)));
                      });
}

void MaskImportJob::cancel() { m_job->cancel(); }
bool MaskImportJob::isRunning() const { return m_job->isRunning(); }

}  // namespace wsi::ui
