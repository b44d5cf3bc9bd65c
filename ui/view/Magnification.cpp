#include "ui/view/Magnification.h"

#include <QCoreApplication>
#include <QLocale>

#include "ui/view/SlideView.h"

namespace wsi::ui {

QString magnificationText(double m) {
  const int decimals = m >= 10 ? 0 : m >= 1 ? 1 : 2;
  QString number = QLocale().toString(m, 'f', decimals);
  if (decimals > 0) {  // "2.0" reads "2"
    const QString zero = QLocale().toString(0.0, 'f', decimals).mid(1);
    if (number.endsWith(zero)) number.chop(zero.size());
  }
  return QCoreApplication::translate("wsi::ui::Magnification", "%1×", "objective magnification").arg(number);
}

bool zoomToMagnification(SlideView& view, double magnification) {
  const auto& slide = view.slide();
  if (!slide || !slide->mppX() || !(*slide->mppX() > 0) || !(view.scale() > 0)) return false;
  const double target = scaleForMagnification(magnification, *slide->mppX());
  view.zoomBy(target / view.scale(), QPointF(view.width() / 2.0, view.height() / 2.0));
  return true;
}

}  // namespace wsi::ui
