#include "ui/main/LaunchOptions.h"

#include <QCoreApplication>
#include <string>
#include <utility>
#include <vector>

#include "core/common/Error.h"
#include "core/common/RoiBoxText.h"

namespace wsi::ui {
namespace {
// The context lupdate gives a free tr() in namespace wsi::ui.
QString tr(const char* s) { return QCoreApplication::translate("wsi::ui", s); }

// The box syntax is core's (core/common/RoiBoxText.h, the same as wsistack-cli register --roi);
// the GUI adds RoiModel's smallest side.
bool parseRoi(const QString& text, RoiItem& roi, QString& error) {
  RoiBoxText r;
  try {
    r = parseRoiBoxText(text.toStdString());
  } catch (const UsageError& e) {
    error = QString::fromStdString(e.subject() + ": " + e.reason());  // "--roi 1,2,x,4: 'x' is not …"
    return false;
  }
  for (const int side : {r.box0.width, r.box0.height}) {
    if (side < RoiModel::kMinSide) {
      error = tr("--roi: a side of %1 px is too small (at least %2 level-0 px)").arg(side).arg(RoiModel::kMinSide);
      return false;
    }
  }
  roi.box0 = QRect(r.box0.x, r.box0.y, r.box0.width, r.box0.height);
  roi.name = QString::fromStdString(r.name);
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
    if (parseRoi(roiText, roi, out.error)) out.rois.push_back(roi);
  }
  std::vector<std::string> names;
  for (const RoiItem& r : out.rois) names.push_back(r.name.toStdString());
  names = withDefaultRoiNames(std::move(names));
  for (size_t k = 0; k < out.rois.size(); ++k) out.rois[k].name = QString::fromStdString(names[k]);
  return out;
}

}  // namespace wsi::ui
