#pragma once
// Wires the alignment check into the main window: a dock (detachable into a large window) that
// follows the session's result, lumen masks, Dice drops and staleness, and writes edited masks
// back to the session shortly after each stroke, undo or redo.
#include <QObject>

class QDockWidget;

namespace wsi::ui {

class AlignmentCheckView;
class MainWindow;

class AlignmentCheckDock : public QObject {
  Q_OBJECT
 public:
  explicit AlignmentCheckDock(MainWindow& window);

  AlignmentCheckView* view() const { return m_view; }
  QDockWidget* dock() const { return m_dock; }

 private:
  void onResultChanged();
  void onMasksChanged();

  MainWindow& m_window;
  AlignmentCheckView* m_view;
  QDockWidget* m_dock;
  bool m_writing = false;  // our own setEditedMasks: not read back
};

}  // namespace wsi::ui
