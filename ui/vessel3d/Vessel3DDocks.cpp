#include "ui/vessel3d/Vessel3DDocks.h"

#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/vessel3d/VesselDock.h"

namespace wsi::ui {

Vessel3DDocks::Vessel3DDocks(MainWindow& window) : QObject(&window), m_window(window), m_dock(new VesselDock) {
  m_dock->setObjectName(QStringLiteral("vesselDock"));
  window.addDock(m_dock, tr("3D vessel"));
  connect(&window, &MainWindow::lumenMasksChanged, this, &Vessel3DDocks::update);
  connect(&window, &MainWindow::registrationChanged, this, &Vessel3DDocks::update);
  connect(m_dock, &VesselDock::lumenSegmented, this,
          [this](const std::vector<RegisteredMasks>& masks) { m_window.setLumenMasks(masks); });
  update();
}

void Vessel3DDocks::update() {
  std::vector<std::pair<std::string, QColor>> colours;
  for (const RoiItem& item : m_window.roiModel()->items()) colours.emplace_back(item.name.toStdString(), item.colour);
  m_dock->setInputs(m_window.lumenMasks(), m_window.registration(), std::move(colours));
}

}  // namespace wsi::ui
