#pragma once
// The Results tab's chart: one line per Dice series in its ROI's colour (the generator truth
// dashed), named "ROI (source)", the pairs whose Dice drops well below the median as large black
// rings, the consecutive pairs on the x axis. No legend: the summary under the chart names each
// series with its colour (a legend in a narrow dock loses its names).
#include <QColor>
#include <functional>
#include <string>
#include <vector>

#include "ui/session/SessionTypes.h"

class QChart;

namespace wsi::ui {

using RoiColour = std::function<QColor(const std::string& roi, size_t index)>;

void clearChart(QChart& chart);
// `pairs`: number of consecutive pairs (sections − 1).
void fillDiceChart(QChart& chart, size_t pairs, const std::vector<DiceSeries>& series, const RoiColour& colour);
// "v1 (segmented)".
QString seriesName(const DiceSeries& series);

}  // namespace wsi::ui
