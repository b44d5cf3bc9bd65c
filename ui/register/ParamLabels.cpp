#include "ui/register/ParamLabels.h"

#include <QCoreApplication>

namespace wsi::ui {

// Every label the generated parameters dialog shows, for lupdate (context wsi::ui::ParamLabels).
// ParamsDialogTest fails when a parameter is added without its label here.
const std::vector<const char*>& paramLabels() {
  static const std::vector<const char*> labels = {
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Analysis max side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Coarse angle step deg"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Coarse max side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Coarse level scale"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Cooling"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Cost"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Cost max side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Disk radius px"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Distance penalty"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Enabled"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Fine"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Fine angle step deg"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Fine candidates"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Fit"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Guard samples"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Histogram bins"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Inlier tolerance px"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Iterations"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Keep area fraction"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Kmeans samples"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Levels"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max jump fraction"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max keypoints"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max pair shift fraction"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max matches"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max roi side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Max step length"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Method"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Min area fraction"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Min matches"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Min sweeps"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Min whole tissue confidence"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Mu"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Neighbours"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Phases"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Preprocess"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Pyramid levels"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Ratio test"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Reference"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Reference side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Refine candidates"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Refine inliers"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Refine max side"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Regional"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Regional enabled"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Reuse fixed images"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Reuse max shift fraction"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Samples"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Search"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Seed"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Segment"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Separation deg"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sift contrast threshold"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sift edge threshold"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sift octave layers"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sift sigma"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sift upsample"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sigma px"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Spatial weight"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Step a"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Step alpha"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Sweeps"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Temperature"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Tissue threshold"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Whole tissue"),
      QT_TRANSLATE_NOOP("wsi::ui::ParamLabels", "Work max side"),
  };
  return labels;
}

QString translatedParamLabel(const QString& englishLabel) {
  return QCoreApplication::translate("wsi::ui::ParamLabels", englishLabel.toUtf8().constData());
}

}  // namespace wsi::ui
