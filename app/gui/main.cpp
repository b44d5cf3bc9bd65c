// wsistack: the desktop application. `wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…` or
// `wsistack PROJECT.wsiproj`.
#include <QApplication>
#include <QIcon>
#include <QSurfaceFormat>

#include "ui/check/AlignmentCheckDock.h"
#include "ui/export/ExportActions.h"
#include "ui/main/Language.h"
#include "ui/main/LaunchOptions.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/project/ProjectController.h"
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

  wsi::ui::installTranslations(app);

  wsi::ui::MainWindow window;
  new wsi::ui::RegistrationDocks(window);  // owned by the window
  new wsi::ui::ExportActions(window);  // File > Export…; owned by the window
  new wsi::ui::Vessel3DDocks(window);  // owned by the window
  auto* projects = new wsi::ui::ProjectController(window);  // after the docks; owned by the window
  new wsi::ui::AlignmentCheckDock(window);  // owned by the window
  wsi::ui::addLanguageMenu(window);
  QApplication::setWindowIcon(window.windowIcon());
  window.show();
  const QStringList args = QApplication::arguments().mid(1);
  if (args.size() == 1 && args.front().endsWith(QStringLiteral(".wsiproj"), Qt::CaseInsensitive)) {
    projects->openProject(args.front());
  } else if (window.applyLaunchOptions(wsi::ui::parseLaunchArguments(args))) {
    projects->markClean();  // what the command line asked for is not an unsaved change
  }
  return QApplication::exec();
}
