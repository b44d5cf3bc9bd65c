#include "ui/vessel3d/Vessel3DDocks.h"

#include "ui/main/MainWindow.h"
#include "ui/roi/RoiModel.h"
#include "ui/session/Session.h"
#include "ui/vessel3d/VesselDock.h"

namespace wsi::ui {

Vessel3DDocks::Vessel3DDocks(MainWindow& window) : QObject(&window), m_window(window), m_dock(new VesselDock) {
  m_dock->setObjectName(QStringLiteral("vesselDock"));
  window.addDock(m_dock, tr("3D vessel"));
  Session* session = window.session();
  connect(session, &Session::lumenChanged, this, &Vessel3DDocks::update);
  connect(session, &Session::resultChanged, this, &Vessel3DDocks::update);
  connect(
      m_dock, &VesselDock::lumenSegmented, this,
      [session](const std::vector<RegisteredMasks>& masks, const std::shared_ptr<const StackRegistration>& forResult,
                const std::vector<std::vector<std::string>>& notes) {
        std::vector<LumenEntry> lumen;
        for (size_t r = 0; r < masks.size(); ++r)
          lumen.push_back(
              {masks[r], MaskOrigin::Segmented, false, r < notes.size() ? notes[r] : std::vector<std::string>{}});
        session->setLumen(std::move(lumen), forResult);
      });
  connect(m_dock, &VesselDock::segmentationRunning, this, [this, session](bool running) {
    session->setWorkRunning(Work::Segmentation, running, [this] { m_dock->cancelSegmentation(); });
  });
  update();
}

void Vessel3DDocks::update() {
  std::vector<std::pair<std::string, QColor>> colours;
  for (const RoiItem& item : m_window.roiModel()->items()) colours.emplace_back(item.name.toStdString(), item.colour);
  m_dock->setInputs(m_window.session()->lumenMasks(), m_window.registration(), std::move(colours));
}

}  // namespace wsi::ui
