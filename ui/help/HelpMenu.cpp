#include "ui/help/HelpMenu.h"

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <vtkVersion.h>
#include <opencv2/core/version.hpp>

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::HelpMenu)
};

}  // namespace

QString userGuidePath() {
  const QString app = QCoreApplication::applicationDirPath();
  const QStringList candidates = {app + QStringLiteral("/../share/doc/wsistack/user-guide.md"),
                                  QStringLiteral("/usr/share/doc/wsistack/user-guide.md"),
                                  QStringLiteral(WSI_DOCS_SOURCE_DIR "/user-guide.md")};
  for (const QString& c : candidates)
    if (QFileInfo::exists(c)) return QFileInfo(c).canonicalFilePath();
  return {};
}

QString aboutText() {
  return Text::tr(
             "<h3>WSIStack %1</h3>"
             "<p>Regional registration of serial whole-slide image stacks around a vessel, the alignment "
             "check, the lumen in 3D and the exports for Fiji, QuPath and ParaView.</p>"
             "<p>Built with Qt %2 (running on %3), OpenCV %4, VTK %5.</p>"
             "<p>The method: Paknezhad et al., “Regional Registration of Whole Slide Image Stacks "
             "Containing Highly Deformed Artefacts”.</p>")
      .arg(QStringLiteral(WSI_VERSION), QStringLiteral(QT_VERSION_STR), QString::fromLatin1(qVersion()),
           QStringLiteral(CV_VERSION), QString::fromLatin1(vtkVersion::GetVTKVersion()));
}

GuideDialog::GuideDialog(const QString& path, QWidget* parent) : QDialog(parent), m_browser(new QTextBrowser(this)) {
  setWindowTitle(Text::tr("WSIStack User Guide"));
  m_browser->setOpenExternalLinks(true);
  m_browser->setSearchPaths({QFileInfo(path).absolutePath()});  // images/… and the other pages
  QFile file(path);
  if (file.open(QIODevice::ReadOnly)) m_browser->setMarkdown(QString::fromUtf8(file.readAll()));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_browser);
  layout->addWidget(buttons);
  resize(900, 760);
}

void addHelpMenu(QMainWindow& window) {
  QMenu* help = window.menuBar()->addMenu(Text::tr("&Help"));
  QAction* guide = help->addAction(Text::tr("&User Guide"), &window, [&window] {
    const QString path = userGuidePath();
    if (path.isEmpty()) {
      QMessageBox::information(&window, Text::tr("User Guide"),
                               Text::tr("The user guide is not installed. It is docs/user-guide.md in the "
                                        "sources, or /usr/share/doc/wsistack/user-guide.md with the package."));
      return;
    }
    auto* dialog = new GuideDialog(path, &window);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
  });
  guide->setObjectName(QStringLiteral("userGuideAction"));
  guide->setShortcut(QKeySequence::HelpContents);
  help->addSeparator();
  QAction* about = help->addAction(Text::tr("&About WSIStack"), &window,
                                   [&window] { QMessageBox::about(&window, Text::tr("About WSIStack"), aboutText()); });
  about->setObjectName(QStringLiteral("aboutAction"));
  help->addAction(Text::tr("About &Qt"), qApp, &QApplication::aboutQt);
}

}  // namespace wsi::ui
