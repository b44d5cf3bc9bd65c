#pragma once
// The application's main window: the slide view in the middle, the slice strip below, the ROI
// list on the right, a status bar. It shows the session (ui/session/Session.h), which holds the
// state: other panels add themselves as docks through addDock() and read and change the state
// through session(). The accessors below are shorthands for the session's.
#include <QMainWindow>
#include <functional>
#include <memory>
#include <vector>

#include "core/io/Stack.h"
#include "core/register/StackRegistrar.h"
#include "ui/session/Session.h"

class QDockWidget;
class QLabel;

namespace wsi::ui {

class MainActions;
class RegisteredSections;
class RoiListWidget;
class RoiModel;
class RoiTool;
class SliceOpener;
class SlideView;
class StatusLabels;
class ThumbnailStrip;
struct RoiItem;
struct LaunchOptions;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Session* session() const { return m_session; }
  // --- shorthands for the session ---
  std::shared_ptr<const Stack> stack() const { return m_session->stack(); }
  int referenceSlice() const { return m_session->referenceSlice(); }
  std::vector<RoiSpec> rois() const { return m_session->rois(); }
  RoiModel* roiModel() const { return m_session->roiModel(); }
  std::shared_ptr<const StackRegistration> registration() const { return m_session->result(); }

  int currentSlice() const { return m_current; }  // index into stack(), -1 when none
  SlideView* slideView() const { return m_view; }
  ThumbnailStrip* thumbnailStrip() const { return m_strip; }
  MainActions* actions() const { return m_actions; }
  // Adds `widget` as a dock on the right (tabbed with the ROI panel); returns the dock.
  QDockWidget* addDock(QWidget* widget, const QString& title);

  // --- commands ---
  // Opens one folder or a list of slide files; false (with a message box) when it fails or the
  // user keeps the running work.
  bool openPaths(const QStringList& paths);
  void setRois(const std::vector<RoiItem>& rois);
  // Opens the stack of the command line and places its ROIs; false when nothing was opened.
  bool applyLaunchOptions(const LaunchOptions& options);
  void setCurrentSlice(int index);
  // Makes the included slice `index` the reference (see Session::setReferenceSlice).
  bool setReferenceSlice(int index) { return m_session->setReferenceSlice(index); }
  void nextSlice();
  void previousSlice();
  void openFolderDialog();
  void openFilesDialog();
  void setRoiMode(bool on);
  // View ▸ Registered Sections: the view shows each section through its merged field in the
  // reference frame (ui/main/RegisteredSections.h) while there is a current registration holding it.
  void setShowRegistered(bool on);
  bool showRegistered() const { return m_showRegistered; }
  bool showingRegistered() const { return m_showingRegistered; }  // the slide shown now is registered
  void deleteSelectedRoi();
  // Asked by closeEvent after running work was confirmed stopped (e.g. the project's Save /
  // Discard / Cancel): false keeps the window open.
  void setCloseGuard(std::function<bool()> guard) { m_closeGuard = std::move(guard); }
  // Asked before a stack is replaced by File ▸ Open…, a recent stack or a drop: running work
  // first (the session asks), then the close guard's question. False cancels.
  bool mayReplaceStack();
  // The side docks never take more than this share of the window's width (a saved layout with a
  // huge dock is brought back to kSideDockShare); called when the window is first shown.
  static constexpr double kMaxSideDockShare = 0.42, kSideDockShare = 0.3;
  void limitSideDocks();

 Q_SIGNALS:
  void currentSliceChanged(int index);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createDocks();
  void connectSession();
  void onStackOpened();
  void onStackChanged();
  void updateReference();
  void updateStatus();
  void addRecent(const QStringList& paths);
  void restoreSettings();
  void onResultChanged();

  Session* m_session;
  std::string m_currentPath;     // the slice shown, so that a reorder keeps it
  std::string m_referenceShown;  // the reference whose size bounds the ROIs
  int m_current = -1;
  int m_openGeneration = 0;
  int m_referenceOpened = -1;
  SlideView* m_view = nullptr;
  ThumbnailStrip* m_strip = nullptr;
  RoiTool* m_roiTool = nullptr;
  RoiListWidget* m_roiList = nullptr;
  QDockWidget* m_roiDock = nullptr;
  SliceOpener* m_opener = nullptr;
  MainActions* m_actions = nullptr;
  StatusLabels* m_status = nullptr;
  std::function<bool()> m_closeGuard;
  bool m_shown = false;
  bool m_showRegistered = false, m_showingRegistered = false;
  QString m_registeredNote;  // why the shown slide is not registered, when asked for
  std::unique_ptr<RegisteredSections> m_registered;
};

}  // namespace wsi::ui
