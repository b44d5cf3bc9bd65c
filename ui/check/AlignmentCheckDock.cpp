#include "ui/check/AlignmentCheckDock.h"

#include <QDockWidget>

#include "ui/check/AlignmentCheckView.h"
#include "ui/check/MaskEditor.h"
#include "ui/main/MainWindow.h"

namespace wsi::ui {

AlignmentCheckDock::AlignmentCheckDock(MainWindow& window)
    : QObject(&window), m_window(window), m_view(new AlignmentCheckView) {
  m_dock = window.addDock(m_view, tr("Alignment check"));
  m_view->editor()->setSink([this](const std::vector<RegisteredMasks>& masks) {
    m_writing = true;
    m_window.setLumenMasks(masks);
    m_writing = false;
  });
  connect(&window, &MainWindow::registrationChanged, this, &AlignmentCheckDock::onRegistrationChanged);
  connect(&window, &MainWindow::lumenMasksChanged, this, &AlignmentCheckDock::onMasksChanged);
  onRegistrationChanged();
}

void AlignmentCheckDock::onRegistrationChanged() {
  m_view->setRegistration(m_window.registration());
  m_view->setMasks(m_window.lumenMasks());
}

void AlignmentCheckDock::onMasksChanged() {
  if (!m_writing) m_view->setMasks(m_window.lumenMasks());
}

}  // namespace wsi::ui
