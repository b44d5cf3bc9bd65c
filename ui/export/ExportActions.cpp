#include "ui/export/ExportActions.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPixmap>

#include "ui/export/ExportDialog.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/session/Session.h"
#include "ui/view/SlideView.h"

namespace wsi::ui {

ExportActions::ExportActions(MainWindow& window)
    : QObject(&window), m_window(window), m_export(new QAction(tr("&Export…"), this)),
      m_screenshot(new QAction(tr("Save Screenshot of View…"), this)) {
  m_export->setObjectName(QStringLiteral("exportAction"));
  m_export->setShortcut(QKeySequence(tr("Ctrl+E")));
  m_export->setStatusTip(tr("Export the registered stack, transforms, masks or Dice for other tools"));
  m_screenshot->setObjectName(QStringLiteral("screenshotAction"));
  QMenu* file = window.actions() ? window.actions()->fileMenu : nullptr;
  if (file) {
    QAction* before = window.actions()->quit;
    file->insertAction(before, m_export);
    file->insertAction(before, m_screenshot);
    file->insertSeparator(before);
  }
  m_export->setEnabled(window.registration() != nullptr);
  connect(window.session(), &Session::resultChanged, this,
          [this] { m_export->setEnabled(m_window.registration() != nullptr); });
  connect(m_export, &QAction::triggered, this, &ExportActions::openDialog);
  connect(m_screenshot, &QAction::triggered, this, &ExportActions::askScreenshot);
}

std::shared_ptr<const ExportInput> ExportActions::currentInput() const {
  const auto reg = m_window.registration();
  if (!reg) return nullptr;
  const Session& session = *m_window.session();
  auto in = std::make_shared<ExportInput>(exportInputFrom(*reg, session.resultInputs().params));  // what it ran with
  in->masks = session.lumenMasks();
  return in;
}

void ExportActions::openDialog() {
  const auto in = currentInput();
  if (!in) return;
  auto* dialog = new ExportDialog(in, &m_window);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();
}

bool ExportActions::saveScreenshot(const QString& path) const {
  const QString part = path + QStringLiteral(".part");
  const QPixmap shot = m_window.slideView()->grab();
  if (shot.isNull() || !shot.save(part, "PNG")) {
    QFile::remove(part);
    return false;
  }
  QFile::remove(path);
  if (!QFile::rename(part, path)) {
    QFile::remove(part);
    return false;
  }
  return true;
}

void ExportActions::askScreenshot() {
  QString path =
      QFileDialog::getSaveFileName(&m_window, tr("Save Screenshot of View"), QString(), tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) path += QStringLiteral(".png");
  if (!saveScreenshot(path))
    QMessageBox::critical(&m_window, tr("Save Screenshot"), tr("%1: cannot write the file").arg(path));
}

}  // namespace wsi::ui
