#pragma once
// Runs wsi::registerStack on its own thread. Progress arrives throttled and queued on the GUI thread;
// cancel() sets the core CancelToken (core checks it between tiles, levels and slices). Exactly one
// of finished / failed / cancelled follows every successful start(), on the GUI thread, after the
// thread has ended (so start() may be called again from the handler). No exception leaves the thread.
#include <memory>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "core/common/Progress.h"
#include "core/register/StackRegistrar.h"

namespace wsi::ui {

class CoreJob;

class RegistrationWorker : public QObject {
  Q_OBJECT
 public:
  explicit RegistrationWorker(QObject* parent = nullptr);
  ~RegistrationWorker() override;  // cancels a running registration and waits for its thread (CoreJob)

  // When set, the pairwise Dice per ROI is computed from this generated stack's ground truth
  // (ground_truth.json + masks) after the registration, on the worker thread: see lastDice().
  void setGroundTruthDir(const QString& dir) { m_truthDir = dir.toStdString(); }

  // False (and nothing happens) while a registration runs.
  bool start(std::vector<std::string> files, std::vector<RoiSpec> rois, RegistrationParams params);
  void cancel();
  bool isRunning() const;
  // [roi][k] = Dice(slice k, slice k+1) of the last finished run; empty without ground truth or
  // when it could not be computed (see lastDiceError()).
  const std::vector<std::vector<double>>& lastDice() const { return m_dice; }
  const QString& lastDiceError() const { return m_diceError; }

 Q_SIGNALS:
  void progress(wsi::ProgressStage stage, int done, int total, const QString& detail);
  void finished(std::shared_ptr<const wsi::StackRegistration> result);
  void failed(const QString& message);
  void cancelled();

 private:
  CoreJob* m_job;
  std::string m_truthDir;
  std::vector<std::vector<double>> m_dice;
  QString m_diceError;
};

}  // namespace wsi::ui
