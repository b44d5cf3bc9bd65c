#include "ui/vessel3d/MeshSummary.h"

#include <QCoreApplication>
#include <QLocale>

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::VesselDock)
};

constexpr double kUm3PerMm3 = 1e9;
constexpr double kUmPerMm = 1e3;

}  // namespace

QString volumeText(double um3, bool physical) {
  const QLocale locale;
  if (!physical) return Text::tr("%1 px³").arg(locale.toString(um3, 'f', 0));
  const double mm3 = um3 / kUm3PerMm3;
  if (mm3 >= 1) return Text::tr("%1 mm³").arg(locale.toString(mm3, 'f', mm3 < 10 ? 3 : 1));
  return Text::tr("%1 µm³").arg(locale.toString(um3, 'f', 0));
}

QString lengthText(double um, bool physical) {
  const QLocale locale;
  if (!physical) return Text::tr("%1 px").arg(locale.toString(um, 'f', 0));
  if (um >= 10 * kUmPerMm) return Text::tr("%1 mm").arg(locale.toString(um / kUmPerMm, 'f', 2));
  return Text::tr("%1 µm").arg(locale.toString(um, 'f', 1));
}

QString meshSummary(const QString& roi, const MeshStats& stats, bool physical) {
  QString line = Text::tr("%1: volume %2, length %3, %n triangles", nullptr, static_cast<int>(stats.triangles))
                     .arg(roi, volumeText(stats.volumeUm3, physical), lengthText(stats.lengthUm, physical));
  if (!physical) line += QLatin1Char(' ') + Text::tr("(µm/px unknown: level-0 px)");
  return line;
}

}  // namespace wsi::ui
