// wsistack: the desktop application. `wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…`
#include <QApplication>
#include <QIcon>
#include <QMessageBox>

#include "ui/main/LaunchOptions.h"
#include "ui/main/MainWindow.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("WSIStack"));
  QApplication::setApplicationName(QStringLiteral("wsistack"));
  QApplication::setApplicationVersion(QStringLiteral(WSI_VERSION));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/wsistack/wsistack.svg")));

  const wsi::ui::LaunchOptions options = wsi::ui::parseLaunchArguments(QApplication::arguments().mid(1));
  wsi::ui::MainWindow window;
  window.show();
  if (!options.error.isEmpty()) {
    QMessageBox::warning(&window, QObject::tr("WSIStack"),
                         QObject::tr("%1\nUsage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…").arg(options.error));
  } else if (!options.paths.isEmpty() && window.openPaths(options.paths)) {
    window.setRois(options.rois);
  }
  return QApplication::exec();
}
