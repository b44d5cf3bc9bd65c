#pragma once
// Wires the alignment check into the main window: a dock (detachable into a large window) that
// follows MainWindow::registration() and lumenMasks(), and writes edited masks back with
// MainWindow::setLumenMasks shortly after each stroke, undo or redo.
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
  void onRegistrationChanged();
  void onMasksChanged();

  MainWindow& m_window;
  AlignmentCheckView* m_view;
  QDockWidget* m_dock;
  bool m_writing = false;  // our own setLumenMasks: not read back
};

}  // namespace wsi::ui
