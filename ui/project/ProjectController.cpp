#include "ui/project/ProjectController.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>

#include "core/common/Error.h"
#include "core/io/Stack.h"
#include "core/project/Project.h"
#include "ui/common/CoreJob.h"
#include "ui/common/RecentList.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/project/ProjectState.h"

namespace wsi::ui {
namespace {

const QString kRecentKey = QStringLiteral("recentProjects");
const QString kDirKey = QStringLiteral("project/lastDir");
const QString kSuffix = QStringLiteral("wsiproj");

}  // namespace

ProjectController::ProjectController(MainWindow& window) : QObject(&window), m_window(window) {
  m_askSave = [this](const QString& name) {
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"), tr("The project “%1” has unsaved changes.").arg(name),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, &m_window);
    box.setInformativeText(tr("Do you want to save them?"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    return answer == QMessageBox::Save      ? CloseAnswer::Save
           : answer == QMessageBox::Discard ? CloseAnswer::Discard
                                            : CloseAnswer::Cancel;
  };
  m_showMessage = [this](const QString& title, const QString& text) { QMessageBox::warning(&m_window, title, text); };
  const QString filter = tr("WSIStack projects (*.wsiproj);;JSON files (*.json);;All files (*)");
  m_askPath = [this, filter](bool save, const QString& dir) {
    return save ? QFileDialog::getSaveFileName(&m_window, tr("Save Project As"), dir, filter)
                : QFileDialog::getOpenFileName(&m_window, tr("Open Project"), dir, filter);
  };
  createActions();
  connectChanges();
  m_window.setCloseGuard([this] { return maybeSave(); });
  m_window.actions()->openGuard = [this] { return maybeSave(); };
  updateTitle();
}

void ProjectController::createActions() {
  MainActions* actions = m_window.actions();
  QMenu* file = actions->fileMenu;
  QAction* before = actions->quit;
  m_open = new QAction(tr("Open &Project…"), this);
  m_open->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(m_open, &QAction::triggered, this, &ProjectController::openDialog);
  m_recentMenu = new QMenu(tr("Recent Pro&jects"), &m_window);
  m_save = new QAction(tr("&Save Project"), this);
  m_save->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_S));
  connect(m_save, &QAction::triggered, this, [this] { save(); });
  m_saveAs = new QAction(tr("Save Project &As…"), this);
  m_saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(m_saveAs, &QAction::triggered, this, [this] { saveAs(); });
  file->insertAction(before, m_open);
  file->insertMenu(before, m_recentMenu);
  file->insertSeparator(before);
  file->insertAction(before, m_save);
  file->insertAction(before, m_saveAs);
  file->insertSeparator(before);
  fillRecentMenu();
}

void ProjectController::connectChanges() {
  connect(m_window.session(), &Session::stackOpened, this, &ProjectController::onStackOpened);
  connect(m_window.session(), &Session::stackChanged, this,
          &ProjectController::updateTitle);  // MainWindow may set its own
}

QString ProjectController::displayName() const {
  if (!m_path.isEmpty()) return QFileInfo(m_path).completeBaseName();
  const auto stack = m_window.stack();
  if (!stack || stack->size() == 0) return {};
  return tr("%1 (not saved as a project)")
      .arg(QFileInfo(QString::fromStdString(stack->slice(0).path())).dir().dirName());
}

bool ProjectController::isModified() const { return m_window.session()->isModified(); }

void ProjectController::updateTitle() {
  const QString name = displayName();
  m_window.setWindowTitle(name.isEmpty() ? tr("WSIStack[*]") : tr("WSIStack — %1[*]").arg(name));
}

void ProjectController::setPath(const QString& path) {
  const bool changed = path != m_path;
  m_path = path;
  updateTitle();
  if (changed) Q_EMIT projectPathChanged(m_path);
}

void ProjectController::markClean() { m_window.session()->markClean(); }

void ProjectController::onStackOpened() {
  if (m_loading) return;
  setPath({});  // another stack: a new, unsaved project that holds nothing of the user's yet
  updateTitle();
}

void ProjectController::message(const QString& title, const QString& text) {
  m_lastMessage = text;
  if (m_showMessage) m_showMessage(title, text);
}

void ProjectController::openDialog() {
  const QString path = m_askPath ? m_askPath(false, startDir()) : QString();
  if (!path.isEmpty()) openProject(path);
}

bool ProjectController::openProject(const QString& path) {
  Project project;
  try {
    project = loadProject(path.toStdString());
  } catch (const std::exception& e) {
    message(tr("Cannot open the project"),
            tr("Cannot open the project %1:\n%2").arg(QDir::toNativeSeparators(path), errorReason(e)));
    return false;
  }
  const QStringList missing = missingSlides(project);
  if (!missing.isEmpty()) {
    message(tr("Slides not found"),
            tr("The project %1 refers to %n slide file(s) that do not exist (moved or renamed?):\n%2\n\n"
               "Put the slides back or correct their paths in the project file.",
               nullptr, int(missing.size()))
                .arg(QDir::toNativeSeparators(path), missing.join(QLatin1Char('\n'))));
    return false;
  }
  if (!m_window.session()->confirmStopWork(tr("Opening a project")) || !maybeSave()) return false;
  return applyProject(path, project);
}

bool ProjectController::applyProject(const QString& path, const Project& project) {
  QString why;
  m_loading = true;
  bool opened = false;
  try {
    opened = ui::applyProject(*m_window.session(), project, &why);
  } catch (const std::exception& e) {
    message(tr("Cannot open the project"),
            tr("Cannot open the project %1:\n%2").arg(QDir::toNativeSeparators(path), errorReason(e)));
  }
  m_loading = false;
  if (!opened) return false;
  setPath(QFileInfo(path).absoluteFilePath());
  markClean();
  rememberDir(path);
  addRecent(m_path);
  if (!why.isEmpty()) message(tr("Result not restored"), tr("The registration result was not restored: %1.").arg(why));
  if (project.reference != m_window.referenceSlice())
    m_window.statusBar()->showMessage(tr("The project's reference slice %1 is not included; slice %2 is the reference.")
                                          .arg(project.reference + 1)
                                          .arg(m_window.referenceSlice() + 1),
                                      15000);
  else m_window.statusBar()->showMessage(tr("Opened the project %1").arg(QDir::toNativeSeparators(m_path)), 5000);
  return true;
}

bool ProjectController::save() { return m_path.isEmpty() ? saveAs() : saveAs(m_path); }

bool ProjectController::saveAs(const QString& given) {
  if (!m_window.stack()) {
    message(tr("Save Project"), tr("Open a stack first: a project records a stack of slides."));
    return false;
  }
  QString path = given;
  if (path.isEmpty()) path = m_askPath ? m_askPath(true, startDir()) : QString();
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + kSuffix;
  path = QFileInfo(path).absoluteFilePath();
  try {
    saveProject(path.toStdString(), projectFromSession(*m_window.session(), path));
  } catch (const std::exception& e) {
    message(tr("Cannot save the project"),
            tr("Cannot save the project %1:\n%2").arg(QDir::toNativeSeparators(path), errorReason(e)));
    return false;
  }
  setPath(path);
  markClean();
  rememberDir(path);
  addRecent(path);
  m_window.statusBar()->showMessage(tr("Project saved to %1").arg(QDir::toNativeSeparators(path)), 5000);
  return true;
}

bool ProjectController::maybeSave() {
  if (!isModified()) return true;
  const CloseAnswer answer = m_askSave ? m_askSave(displayName()) : CloseAnswer::Cancel;
  switch (answer) {
    case CloseAnswer::Save: return save();
    case CloseAnswer::Discard: return true;
    case CloseAnswer::Cancel: return false;
  }
  return false;
}

QString ProjectController::startDir() const {
  const QString dir = QSettings().value(kDirKey).toString();
  if (!dir.isEmpty() && QFileInfo(dir).isDir()) return dir;
  if (const auto stack = m_window.stack(); stack && stack->size() > 0)
    return QFileInfo(QString::fromStdString(stack->slice(0).path())).absolutePath();
  return QDir::homePath();
}

void ProjectController::rememberDir(const QString& path) {
  QSettings().setValue(kDirKey, QFileInfo(path).absolutePath());
}

void ProjectController::addRecent(const QString& path) {
  RecentList(kRecentKey).add(path);
  fillRecentMenu();
}

void ProjectController::fillRecentMenu() {
  m_recentMenu->clear();
  for (const QString& path : RecentList(kRecentKey).entries()) {
    QAction* a = m_recentMenu->addAction(QDir::toNativeSeparators(path));
    connect(a, &QAction::triggered, this, [this, path] { openProject(path); });
  }
  m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
}

}  // namespace wsi::ui
