#pragma once
// The application's main window: the slide view in the middle, the slice strip below, the ROI
// list on the right, a status bar. Other panels (registration, results) add themselves as docks
// through addDock() and read the state through stack(), currentSlice() and rois().
#include <QMainWindow>
#include <functional>
#include <memory>
#include <vector>

#include "core/io/Stack.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"

class QDockWidget;
class QLabel;

namespace wsi::ui {

class MainActions;
class RoiListWidget;
class RoiModel;
class RoiTool;
class SliceOpener;
class SlideView;
class ThumbnailStrip;
struct RoiItem;
struct LaunchOptions;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // --- state for the other panels ---
  // The open stack (an immutable snapshot: reordering makes a new one); null when none.
  std::shared_ptr<const Stack> stack() const { return m_stack; }
  int currentSlice() const { return m_current; }  // index into stack(), -1 when none
  // The slice the stack is registered onto and the ROIs are drawn on: the one chosen with
  // setReferenceSlice() while it is included, else the first included slice; -1 when none.
  int referenceSlice() const;
  std::vector<RoiSpec> rois() const;              // level-0 px of the reference slice
  RoiModel* roiModel() const { return m_rois; }
  SlideView* slideView() const { return m_view; }
  ThumbnailStrip* thumbnailStrip() const { return m_strip; }
  MainActions* actions() const { return m_actions; }
  // The latest registration of the open stack (null before the first one or after the stack
  // changed) and the lumen masks per ROI that go with it (empty when none were made or imported).
  std::shared_ptr<const StackRegistration> registration() const { return m_registration; }
  void setRegistration(std::shared_ptr<const StackRegistration> result);
  const std::vector<RegisteredMasks>& lumenMasks() const { return m_masks; }
  void setLumenMasks(std::vector<RegisteredMasks> masks);
  // Adds `widget` as a dock on the right (tabbed with the ROI panel); returns the dock.
  QDockWidget* addDock(QWidget* widget, const QString& title);

  // --- commands ---
  // Opens one folder or a list of slide files; false (with a message box) when it fails.
  bool openPaths(const QStringList& paths);
  void setRois(const std::vector<RoiItem>& rois);
  // Opens the stack of the command line and places its ROIs; false when nothing was opened.
  bool applyLaunchOptions(const LaunchOptions& options);
  void setCurrentSlice(int index);
  // Makes the included slice `index` the reference (ROIs keep their level-0 coordinates); a
  // change clears the result like a reorder does. False for an excluded or missing slice.
  bool setReferenceSlice(int index);
  void nextSlice();
  void previousSlice();
  void openFolderDialog();
  void openFilesDialog();
  void setRoiMode(bool on);
  void deleteSelectedRoi();
  // Asked by closeEvent (e.g. the project's Save / Discard / Cancel): false keeps the window open.
  void setCloseGuard(std::function<bool()> guard) { m_closeGuard = std::move(guard); }

 Q_SIGNALS:
  void stackChanged();  // opened, reordered, a slice excluded or included
  void currentSliceChanged(int index);
  void roisChanged();
  void registrationChanged();  // a new result, or cleared
  void lumenMasksChanged();    // made, imported or edited

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void createDocks();
  void createStatusBar();
  void applyOrder(const QStringList& paths);
  void setIncluded(int index, bool included);
  void updateReference();
  void updateStatus();
  void addRecent(const QStringList& paths);
  void restoreSettings();

  std::shared_ptr<const Stack> m_stack;
  std::shared_ptr<const StackRegistration> m_registration;
  std::vector<RegisteredMasks> m_masks;
  std::string m_referencePath;  // chosen reference slice; empty: the first included one
  int m_current = -1;
  int m_openGeneration = 0;
  int m_referenceOpened = -1;
  SlideView* m_view = nullptr;
  ThumbnailStrip* m_strip = nullptr;
  RoiModel* m_rois = nullptr;
  RoiTool* m_roiTool = nullptr;
  RoiListWidget* m_roiList = nullptr;
  QDockWidget* m_roiDock = nullptr;
  SliceOpener* m_opener = nullptr;
  MainActions* m_actions = nullptr;
  QLabel* m_posLabel = nullptr;
  QLabel* m_zoomLabel = nullptr;
  QLabel* m_mppLabel = nullptr;
  QLabel* m_sliceLabel = nullptr;
  std::function<bool()> m_closeGuard;
};

}  // namespace wsi::ui
