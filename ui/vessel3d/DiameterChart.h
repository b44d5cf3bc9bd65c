#pragma once
// The 3D dock's diameter chart: the lumen diameter along each analysed vessel's trunk (one line per
// ROI in its colour), distance along the trunk on x, both in the analysis's unit (µm, or level-0 px
// when the slides' µm/px is unknown).
#include <QColor>
#include <vector>

#include "ui/vessel3d/VesselAnalysisJob.h"

class QChart;

namespace wsi::ui {

struct DiameterSeries {
  QString roi;
  QColor colour;
  DiameterProfile profile;
};

// `micrometres`: the unit of the axis titles.
void fillDiameterChart(QChart& chart, const std::vector<DiameterSeries>& series, bool micrometres);

}  // namespace wsi::ui
