#include "ui/vessel3d/LumenSegmentRunner.h"

#include "core/common/Progress.h"
#include "core/lumen/LumenSegmenter.h"
#include "core/lumen/RoiFrame.h"
#include "ui/common/CoreJob.h"

namespace wsi::ui {

std::shared_ptr<const LumenSegmentResult> segmentAllRois(std::shared_ptr<const StackRegistration> registration,
                                                         Progress& progress) {
  auto out = std::make_shared<LumenSegmentResult>();
  out->registration = registration;
  const CaughtOutcome caught = runCaught([&] {
    for (size_t roi = 0; roi < registration->rois.size(); ++roi) {
      const RoiFrame frame = roiFrame(*registration, static_cast<int>(roi), 0);  // automatic mask size
      LumenStack lumen = segmentLumen(frame, LumenParams{}, progress);
      out->masks.push_back(std::move(lumen.masks));
      out->reports.push_back(std::move(lumen.reports));
      std::vector<std::string> notes;
      for (const LumenSectionReport& r : out->reports.back()) notes.push_back(r.text());
      out->notes.push_back(std::move(notes));
    }
  });
  out->cancelled = caught.cancelled;
  out->error = caught.message.toStdString();
  return out;
}

LumenSegmentRunner::LumenSegmentRunner(QObject* parent)
    : QObject(parent), m_job(new CoreJob(QStringLiteral("lumen"), this)) {
  connect(m_job, &CoreJob::progress, this, &LumenSegmentRunner::progress);
  // segmentAllRois reports its own errors; these only catch what escapes it (an allocation)
  connect(m_job, &CoreJob::failed, this, [this](const QString& message) { finishWith(message, false); });
  connect(m_job, &CoreJob::cancelled, this, [this] { finishWith({}, true); });
}

LumenSegmentRunner::~LumenSegmentRunner() = default;  // m_job cancels and waits

bool LumenSegmentRunner::isRunning() const { return m_job->isRunning(); }

void LumenSegmentRunner::start(std::shared_ptr<const StackRegistration> registration) {
  if (m_job->isRunning() || !registration) return;
  m_job->start([registration](Progress& p) { return segmentAllRois(registration, p); },
               [this](const std::shared_ptr<const LumenSegmentResult>& result) { Q_EMIT finished(result); });
}

void LumenSegmentRunner::cancel() { m_job->cancel(); }

void LumenSegmentRunner::finishWith(QString error, bool cancelled) {
  auto result = std::make_shared<LumenSegmentResult>();
  result->error = error.toStdString();
  result->cancelled = cancelled;
  Q_EMIT finished(result);
}

}  // namespace wsi::ui
