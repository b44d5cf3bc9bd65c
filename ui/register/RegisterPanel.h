#pragma once
// The 'Register' panel: Run, Parameters…, a progress bar with "stage — slice i of n", Cancel. Owns a
// RegistrationWorker. With a session (setSession) the inputs and the parameters are the session's,
// and the session knows while the run goes on (it asks before changing its inputs); without one
// (the panel alone, in tests) the inputs come from a provider asked at Run time and the panel keeps
// its own parameters.
#include <functional>
#include <memory>
#include <vector>

#include <QWidget>

#include "core/register/StackRegistrar.h"
#include "ui/session/SessionTypes.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace wsi::ui {

class RegistrationWorker;
class Session;

struct RegistrationInput {
  std::vector<std::string> files;  // active slices, in order
  std::vector<RoiSpec> rois;
  int reference = 0;  // index into `files`
};

class RegisterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RegisterPanel(QWidget* parent = nullptr);

  void setSession(Session* session);
  // Without a session: called at Run to get the current stack and ROIs.
  void setInputProvider(std::function<RegistrationInput()> provider) { m_provider = std::move(provider); }
  // The session's parameters when there is one (setParams then changes them there).
  void setParams(const RegistrationParams& params);
  const RegistrationParams& params() const;
  // What the last run started with (its files, ROIs, reference and parameters).
  const RunInputs& runInputs() const { return *m_runInputs; }
  // Optional: a generated stack's folder; then Dice per pair comes with the result.
  void setGroundTruthDir(const QString& dir);

  RegistrationWorker* worker() const { return m_worker; }
  QPushButton* runButton() const { return m_run; }
  QPushButton* cancelButton() const { return m_cancel; }
  QProgressBar* progressBar() const { return m_bar; }
  QString stateText() const;  // the line under the bar: notes, hints, why a run failed

 public Q_SLOTS:
  // Starts the registration (does nothing while one runs). Emits failed() for missing input.
  void run();
  void cancel();
  void editParams();

 Q_SIGNALS:
  void resultReady(std::shared_ptr<const wsi::StackRegistration> result,
                   const std::vector<std::vector<double>>& dicePerRoi);
  void failed(const QString& message);  // also shown in a message box unless quiet
  void paramsChanged(const wsi::RegistrationParams& params);
  void runningChanged(bool running);

 public:
  // Tests: no modal message box on failure.
  void setQuiet(bool quiet) { m_quiet = quiet; }

 private:
  void onProgress(ProgressStage stage, int done, int total, const QString& detail);
  void setRunning(bool running);
  void onFailed(const QString& message);
  void hint(const QString& message);  // missing input: not a failure
  // RegistrationParams::notes on the state line (a note no longer true is taken away).
  void showNotes(const RegistrationParams& params);

  Session* m_session = nullptr;
  std::function<RegistrationInput()> m_provider;
  RegistrationParams m_params;
  std::shared_ptr<RunInputs> m_runInputs = std::make_shared<RunInputs>();
  RegistrationWorker* m_worker;
  QPushButton* m_run;
  QPushButton* m_paramsButton;
  QPushButton* m_cancel;
  QProgressBar* m_bar;
  QLabel* m_state;
  QString m_note;   // the note showNotes last put on m_state ("" for none)
  QString m_slice;  // "slice i of n" of the pair being registered
  bool m_quiet = false;
};

}  // namespace wsi::ui
