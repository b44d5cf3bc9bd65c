#pragma once
// File ▸ Open Project… / Save Project / Save Project As… / Recent Projects for the main window.
// A project (core/project/Project.h, a JSON file the CLI reads too) holds the session: the stack
// order and exclusions, the reference, the ROIs, the registration parameters, the last result and
// its lumen masks. The window title shows the project's name and `*` while the session has unsaved
// changes (Session::isModified); closing a modified project asks Save / Discard / Cancel.
//
// Created in app/gui/main.cpp; owned by the window.
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <vector>

#include "core/register/StackRegistrar.h"

class QAction;
class QMenu;

namespace wsi {
struct Project;
}

namespace wsi::ui {

class MainWindow;

class ProjectController : public QObject {
  Q_OBJECT
 public:
  enum class CloseAnswer { Save, Discard, Cancel };
  // Asked when unsaved changes would be lost; `name` is the project's display name.
  using AskSave = std::function<CloseAnswer(const QString& name)>;
  // Shows an error or a notice (default: a message box).
  using ShowMessage = std::function<void(const QString& title, const QString& text)>;
  // Asks for a file name (default: a file dialog); empty = cancelled.
  using AskPath = std::function<QString(bool save, const QString& startDir)>;

  explicit ProjectController(MainWindow& window);

  const QString& projectPath() const { return m_path; }  // empty: never saved
  QString displayName() const;
  bool isModified() const;

  // Loads `path` and replaces the session (asking first when it has unsaved changes). On any
  // error the session is left as it was and a message names the file and the field.
  bool openProject(const QString& path);
  bool save();                            // Save As when the project has no file yet
  bool saveAs(const QString& path = {});  // empty: ask for a name
  // True when the caller may go on (saved, discarded or nothing to save); false = cancelled.
  bool maybeSave();
  // The session as it is now counts as unchanged (e.g. after the command line placed its ROIs).
  void markClean();

  void setAskSave(AskSave f) { m_askSave = std::move(f); }
  void setShowMessage(ShowMessage f) { m_showMessage = std::move(f); }
  void setAskPath(AskPath f) { m_askPath = std::move(f); }
  const QString& lastMessage() const { return m_lastMessage; }  // the last one shown (tests)

  QAction* openAction() const { return m_open; }
  QAction* saveAction() const { return m_save; }
  QAction* saveAsAction() const { return m_saveAs; }
  QMenu* recentMenu() const { return m_recentMenu; }

 Q_SIGNALS:
  void projectPathChanged(const QString& path);

 private:
  void createActions();
  void connectChanges();
  void openDialog();
  void setPath(const QString& path);
  void updateTitle();
  void onStackOpened();
  void message(const QString& title, const QString& text);
  void addRecent(const QString& path);
  void fillRecentMenu();
  QString startDir() const;
  void rememberDir(const QString& path);
  bool applyProject(const QString& path, const Project& project);

  MainWindow& m_window;
  QString m_path;
  bool m_loading = false;  // opening a project: its stack is not "another stack"
  AskSave m_askSave;
  ShowMessage m_showMessage;
  AskPath m_askPath;
  QString m_lastMessage;
  QAction* m_open = nullptr;
  QAction* m_save = nullptr;
  QAction* m_saveAs = nullptr;
  QMenu* m_recentMenu = nullptr;
};

}  // namespace wsi::ui
