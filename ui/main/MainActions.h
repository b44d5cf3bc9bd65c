#pragma once
// The main window's actions, menus and toolbar (File, Edit, View), with their shortcuts.
#include <QList>
#include <QObject>
#include <QStringList>
#include <functional>

class QAction;
class QMenu;
class QToolBar;

namespace wsi::ui {

class MainWindow;

class MainActions : public QObject {
  Q_OBJECT
 public:
  explicit MainActions(MainWindow* window);

  QMenu* fileMenu = nullptr;
  QMenu* editMenu = nullptr;
  QMenu* viewMenu = nullptr;
  QMenu* recentMenu = nullptr;
  QToolBar* toolBar = nullptr;

  QAction* openFolder = nullptr;
  QAction* openFiles = nullptr;
  QAction* quit = nullptr;
  QAction* undo = nullptr;
  QAction* redo = nullptr;
  QAction* roiMode = nullptr;
  QAction* deleteRoi = nullptr;
  QAction* useAsReference = nullptr;
  QAction* zoomIn = nullptr;
  QAction* zoomOut = nullptr;
  QAction* actualSize = nullptr;
  QAction* fit = nullptr;
  QAction* nextSlice = nullptr;
  QAction* previousSlice = nullptr;
  QAction* registeredSections = nullptr;  // the main view shows the sections registered (Ctrl+G)
  QAction* scaleBar = nullptr;
  QAction* overview = nullptr;
  QList<QAction*> magnifications;  // 5×, 10×, 20×, 40× (Ctrl+1 … Ctrl+4)

  // Recent entries: a folder, or files joined by '\n'.
  void setRecent(const QStringList& entries);
  // Asked (after the session's question about running work, see MainWindow::mayReplaceStack)
  // before File ▸ Open Folder / Open Files / a recent stack replaces the open one (e.g. the
  // project's Save / Discard / Cancel); false cancels the command.
  std::function<bool()> openGuard;
  bool mayOpen() const;

 private:
  void createFileMenu();
  void createEditMenu();
  void createViewMenu();
  void createViewerActions();
  void createToolBar();

  MainWindow* m_window;
};

}  // namespace wsi::ui
