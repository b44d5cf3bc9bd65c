#include "ui/check/AlignmentCheckDock.h"

#include <QDockWidget>

#include "ui/check/AlignmentCheckView.h"
#include "ui/check/MaskEditor.h"
#include "ui/main/MainWindow.h"
#include "ui/session/Session.h"

namespace wsi::ui {

AlignmentCheckDock::AlignmentCheckDock(MainWindow& window)
    : QObject(&window), m_window(window), m_view(new AlignmentCheckView) {
  m_dock = window.addDock(m_view, tr("Alignment check"));
  Session* session = window.session();
  m_view->editor()->setSink([this, session](const std::vector<RegisteredMasks>& masks) {
    m_writing = true;
    session->setEditedMasks(masks);
    m_writing = false;
  });
  connect(session, &Session::resultChanged, this, &AlignmentCheckDock::onResultChanged);
  connect(session, &Session::lumenChanged, this, &AlignmentCheckDock::onMasksChanged);
  connect(session, &Session::staleChanged, this, [this, session] { m_view->setStaleText(session->staleText()); });
  connect(session, &Session::diceChanged, this, [this, session] { m_view->setDiceSeries(session->dice()); });
  onResultChanged();
}

void AlignmentCheckDock::onResultChanged() {
  Session* session = m_window.session();
  m_view->setRegistration(session->result());
  m_view->setMasks(session->lumenMasks());
  m_view->setDiceSeries(session->dice());
  m_view->setStaleText(session->staleText());
}

void AlignmentCheckDock::onMasksChanged() {
  if (!m_writing) m_view->setMasks(m_window.session()->lumenMasks());
}

}  // namespace wsi::ui
