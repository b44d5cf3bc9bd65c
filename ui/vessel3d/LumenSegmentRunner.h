#pragma once
// Runs core/lumen's semi-automatic segmentation for every ROI of a registration on a worker
// thread (a CoreJob; seeded at each ROI's centre, propagated along the stack) and hands the masks
// back to the GUI thread. One run at a time; cancel() stops it, the destructor waits for it.
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/lumen/LumenReport.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

class CoreJob;

struct LumenSegmentResult {
  std::shared_ptr<const StackRegistration> registration;  // what was segmented
  std::vector<RegisteredMasks> masks;                     // one per ROI, in the registration's ROI order
  std::vector<std::vector<std::string>> notes;            // [roi][section]: what the segmentation says of it
  std::vector<std::vector<LumenSectionReport>> reports;   // [roi][section]: status and leak flags
  std::string error;                                      // empty when every ROI was segmented
  bool cancelled = false;
};

class LumenSegmentRunner : public QObject {
  Q_OBJECT
 public:
  explicit LumenSegmentRunner(QObject* parent = nullptr);
  ~LumenSegmentRunner() override;

  bool isRunning() const;
  void start(std::shared_ptr<const StackRegistration> registration);
  void cancel();

 Q_SIGNALS:
  void progress(wsi::ProgressStage stage, int done, int total, const QString& detail);
  // After every start() that ran, also after an error or a cancel (see the result's fields).
  void finished(const std::shared_ptr<const LumenSegmentResult>& result);

 private:
  void finishWith(QString error, bool cancelled);

  CoreJob* m_job;
};

// The work itself (any thread, never throws).
std::shared_ptr<const LumenSegmentResult> segmentAllRois(std::shared_ptr<const StackRegistration> registration,
                                                         Progress& progress);

}  // namespace wsi::ui
