// wsistack: the desktop application. `wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…` or
// `wsistack PROJECT.wsiproj`.
#include <QApplication>
#include <QIcon>
#include <QMessageBox>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>

#include "ui/check/AlignmentCheckDock.h"
#include "ui/export/ExportActions.h"
#include "ui/help/HelpMenu.h"
#include "ui/lumen/ImportActions.h"
#include "ui/main/Language.h"
#include "ui/main/LaunchOptions.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/project/ProjectController.h"
#include "ui/suggest/VesselSuggestActions.h"
#include "ui/vessel3d/Vessel3DDocks.h"
#include "ui/vessel3d/VtkOpenGLBridge.h"

int main(int argc, char** argv) {
  // The 3D view renders VTK in Qt's GL context: OpenGL 3.2 core, no multisampling, set before
  // the QApplication exists.
  QSurfaceFormat::setDefaultFormat(wsi::ui::VtkOpenGLBridge::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("WSIStack"));
  QApplication::setApplicationName(QStringLiteral("wsistack"));
  QApplication::setApplicationVersion(QStringLiteral(WSI_VERSION));

  const QString language = wsi::ui::installTranslations(app);

  wsi::ui::MainWindow window;
  new wsi::ui::RegistrationDocks(window);  // owned by the window
  new wsi::ui::ExportActions(window);      // File > Export…; owned by the window
  new wsi::ui::ImportActions(window);      // File > Import Lumen Masks… / QuPath Annotations…; owned by the window
  new wsi::ui::Vessel3DDocks(window);      // owned by the window
  new wsi::ui::VesselSuggestActions(window);                // Edit > Suggest Vessels; owned by the window
  auto* projects = new wsi::ui::ProjectController(window);  // owned by the window
  new wsi::ui::AlignmentCheckDock(window);                  // owned by the window
  wsi::ui::addLanguageMenu(window);
  wsi::ui::addHelpMenu(window);
  QApplication::setWindowIcon(window.windowIcon());
  window.show();
  if (const QString font = wsi::ui::missingFontMessage(language); !font.isEmpty()) {
    window.statusBar()->showMessage(font);
    QTimer::singleShot(0, &window,
                       [&window, font] { QMessageBox::warning(&window, QStringLiteral("WSIStack"), font); });
  }
  const QStringList args = QApplication::arguments().mid(1);
  if (args.size() == 1 && args.front().endsWith(QStringLiteral(".wsiproj"), Qt::CaseInsensitive)) {
    projects->openProject(args.front());
  } else if (window.applyLaunchOptions(wsi::ui::parseLaunchArguments(args))) {
    projects->markClean();  // what the command line asked for is not an unsaved change
  }
  return QApplication::exec();
}
