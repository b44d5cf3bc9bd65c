#include "ui/vessel3d/ExportPaths.h"

#include <QDir>
#include <QFileInfo>

namespace wsi::ui {

namespace {

QString safeName(const std::string& roi) {
  QString s = QString::fromStdString(roi);
  for (QChar& c : s)
    if (!c.isLetterOrNumber() && c != QLatin1Char('-')) c = QLatin1Char('_');
  return s.isEmpty() ? QStringLiteral("roi") : s;
}

}  // namespace

QString besidePath(const QString& path, const QString& suffix) {
  const QFileInfo info(path);
  return info.dir().filePath(info.completeBaseName() + suffix);
}

QString perRoiPath(const QString& path, const std::string& roi) {
  return besidePath(path, QLatin1Char('_') + safeName(roi) + QLatin1Char('.') + QFileInfo(path).suffix());
}

QString withFilterSuffix(const QString& path, const QString& filter) {
  if (!QFileInfo(path).suffix().isEmpty()) return path;
  const int star = filter.indexOf(QLatin1String("*."));
  if (star < 0) return path;
  return path + filter.mid(star + 1, filter.indexOf(QLatin1Char(')'), star) - star - 1);
}

}  // namespace wsi::ui
