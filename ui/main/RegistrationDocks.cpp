#include "ui/main/RegistrationDocks.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QStatusBar>

#include "core/io/Stack.h"
#include "core/project/Project.h"
#include "ui/main/MainWindow.h"
#include "ui/register/RegisterPanel.h"
#include "ui/results/ResultsPanel.h"

namespace wsi::ui {

RegistrationInput registrationInput(const MainWindow& window) {
  RegistrationInput in;
  const auto stack = window.stack();
  if (!stack) return in;
  const int reference = window.referenceSlice();
  for (size_t i : stack->activeIndices()) {
    if (static_cast<int>(i) == reference) in.reference = static_cast<int>(in.files.size());
    in.files.push_back(stack->slice(i).path());
  }
  in.rois = window.rois();
  return in;
}

RegistrationDocks::RegistrationDocks(MainWindow& window)
    : QObject(&window), m_window(window), m_register(new RegisterPanel), m_results(new ResultsPanel) {
  window.addDock(m_register, tr("Register"));
  window.addDock(m_results, tr("Results"));
  m_register->setInputProvider([this] { return registrationInput(m_window); });
  connect(&window, &MainWindow::stackChanged, this, &RegistrationDocks::onStackChanged);
  connect(m_register, &RegisterPanel::resultReady, this, &RegistrationDocks::onResult);
  // A stack change clears the window's result: the results panel must not keep showing it.
  connect(&window, &MainWindow::registrationChanged, this, [this] {
    if (!m_window.registration()) m_results->clear();
  });
  onStackChanged();
}

void RegistrationDocks::onStackChanged() {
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
  m_results->setResult(result, dice);
  m_window.setRegistration(result);
  const auto stack = m_window.stack();
  if (!stack) return;
  Project project;
  for (size_t i = 0; i < stack->size(); ++i)
    project.slices.push_back({stack->slice(i).path(), stack->slice(i).excluded()});
  project.reference = std::max(0, m_window.referenceSlice());
  for (const auto& roi : m_window.rois()) project.rois.push_back({roi.name, roi.box0});
  project.params = m_register->params();
  project.setResult(*result, dice);
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  m_autosave = dir + QStringLiteral("/autosave.wsiproj");
  try {
    saveProject(m_autosave.toStdString(), project);
    m_window.statusBar()->showMessage(tr("Registration finished; saved to %1").arg(m_autosave), 8000);
  } catch (const std::exception& e) {
    m_window.statusBar()->showMessage(tr("Registration finished, but the autosave failed: %1").arg(e.what()), 8000);
  }
}

}  // namespace wsi::ui
