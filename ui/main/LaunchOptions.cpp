#include "ui/main/LaunchOptions.h"

#include <QCoreApplication>

namespace wsi::ui {
namespace {
// The context lupdate gives a free tr() in namespace wsi::ui.
QString tr(const char* s) { return QCoreApplication::translate("wsi::ui", s); }

bool parseRoi(const QString& text, RoiItem& roi, QString& error) {
  const QStringList parts = text.split(QLatin1Char(','));
  if (parts.size() < 4) {
    error = tr("--roi needs x,y,w,h[,name], got \"%1\"").arg(text);
    return false;
  }
  int v[4];
  for (int i = 0; i < 4; ++i) {
    bool ok = false;
    v[i] = parts[i].trimmed().toInt(&ok);
    if (!ok || v[i] < 0 || (i >= 2 && v[i] == 0)) {
      error = tr("--roi: \"%1\" is not a valid %2").arg(parts[i], i < 2 ? tr("coordinate") : tr("size"));
      return false;
    }
    if (i >= 2 && v[i] < RoiModel::kMinSide) {
      error = tr("--roi: a side of %1 px is too small (at least %2 level-0 px)").arg(v[i]).arg(RoiModel::kMinSide);
      return false;
    }
  }
  roi.box0 = QRect(v[0], v[1], v[2], v[3]);
  roi.name = parts.size() > 4 ? parts.mid(4).join(QLatin1Char(',')).trimmed() : QString();
  return true;
}
}  // namespace

LaunchOptions parseLaunchArguments(const QStringList& args) {
  LaunchOptions out;
  for (int i = 0; i < args.size() && out.error.isEmpty(); ++i) {
    const QString& a = args[i];
    QString roiText;
    if (a == QLatin1String("--roi")) {
      if (i + 1 >= args.size()) {
        out.error = tr("--roi needs a value x,y,w,h[,name]");
        break;
      }
      roiText = args[++i];
    } else if (a.startsWith(QLatin1String("--roi="))) {
      roiText = a.mid(6);
    } else if (a.startsWith(QLatin1String("--"))) {
      out.error = tr("unknown option %1").arg(a);
      break;
    } else {
      out.paths << a;
      continue;
    }
    RoiItem roi;
    if (parseRoi(roiText, roi, out.error)) {
      if (roi.name.isEmpty()) roi.name = tr("ROI %1").arg(out.rois.size() + 1);
      out.rois.push_back(roi);
    }
  }
  return out;
}

}  // namespace wsi::ui
