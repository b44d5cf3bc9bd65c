#include "ui/main/RegistrationDocks.h"

#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QStandardPaths>
#include <QStatusBar>

#include "core/io/Stack.h"
#include "core/project/Project.h"
#include "ui/main/MainWindow.h"
#include "ui/project/ProjectState.h"
#include "ui/register/RegisterPanel.h"
#include "ui/results/ResultsPanel.h"

namespace wsi::ui {

RegistrationInput registrationInput(const MainWindow& window) {
  const RunInputs in = window.session()->currentInputs();
  return RegistrationInput{in.files, in.rois, in.reference};
}

RegistrationDocks::RegistrationDocks(MainWindow& window)
    : QObject(&window), m_window(window), m_register(new RegisterPanel), m_results(new ResultsPanel) {
  window.addDock(m_register, tr("Register"));
  window.addDock(m_results, tr("Results"));
  Session* session = window.session();
  m_register->setSession(session);
  m_results->setSession(session);
  connect(session, &Session::stackOpened, this, &RegistrationDocks::onStackOpened);
  connect(m_register, &RegisterPanel::resultReady, this, &RegistrationDocks::onResult);
  onStackOpened();
}

void RegistrationDocks::onStackOpened() {
  // A generated stack carries its ground truth: Dice is then reported for every pair.
  const auto stack = m_window.stack();
  QString truth;
  if (stack && stack->size() > 0) {
    const QDir dir = QFileInfo(QString::fromStdString(stack->slice(0).path())).dir();
    if (dir.exists(QStringLiteral("ground_truth.json"))) truth = dir.absolutePath();
  }
  m_register->setGroundTruthDir(truth);
}

void RegistrationDocks::onResult(const std::shared_ptr<const StackRegistration>& result,
                                 const std::vector<std::vector<double>>& dice) {
  // The session checks that the result belongs to the open stack; a dropped one is not saved.
  if (!m_window.session()->setResult(result, m_register->runInputs(), dice)) return;
  if (auto* dock = qobject_cast<QDockWidget*>(m_results->parentWidget())) dock->raise();  // show what came back
  autosave();
}

void RegistrationDocks::autosave() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  m_autosave = dir + QStringLiteral("/autosave.wsiproj");
  try {
    saveProject(m_autosave.toStdString(), projectFromSession(*m_window.session(), {}));
    m_window.statusBar()->showMessage(tr("Registration finished; saved to %1").arg(m_autosave), 8000);
  } catch (const std::exception& e) {
    m_window.statusBar()->showMessage(tr("Registration finished, but the autosave failed: %1").arg(e.what()), 8000);
  }
}

}  // namespace wsi::ui
