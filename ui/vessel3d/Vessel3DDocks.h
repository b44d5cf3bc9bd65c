#pragma once
// Wires the 3D vessel panel into the main window: every change of the lumen masks or of the
// registration rebuilds the surfaces (colours from the ROI list). Created once in app/gui/main.cpp.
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
