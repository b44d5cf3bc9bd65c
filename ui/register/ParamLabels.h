#pragma once
// Translatable labels of the generated parameters dialog: labels are made from the JSON keys
// ("siftOctaveLayers" → "Sift octave layers") and translated in the context wsi::ui::ParamLabels.
#include <vector>

#include <QString>

namespace wsi::ui {

const std::vector<const char*>& paramLabels();
QString translatedParamLabel(const QString& englishLabel);

}  // namespace wsi::ui
