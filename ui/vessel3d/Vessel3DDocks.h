#pragma once
// Wires the 3D vessel panel into the main window: every change of the session's lumen masks or
// result rebuilds the surfaces (colours from the ROI list), "Segment lumen" hands its masks to the
// session (for the result they were made for) and the session knows while it runs (Quit and
// opening another stack ask first). Created once in app/gui/main.cpp.
#include <QObject>

namespace wsi::ui {

class MainWindow;
class VesselDock;

class Vessel3DDocks : public QObject {
  Q_OBJECT
 public:
  explicit Vessel3DDocks(MainWindow& window);
  VesselDock* dock() const { return m_dock; }

 private:
  void update();

  MainWindow& m_window;
  VesselDock* m_dock;
};

}  // namespace wsi::ui
