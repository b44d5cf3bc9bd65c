#pragma once
// Objective magnification from the slide's µm per pixel, as slide viewers (QuPath, ASAP, the
// scanners' own) label it: 10 µm per screen pixel at 1×, so a 0.25 µm/px scan shown 1:1 is 40×.
#include <QString>
#include <array>

namespace wsi::ui {

constexpr double kMicronsPerPixelAtOneX = 10.0;
constexpr std::array<double, 4> kMagnificationPresets = {5, 10, 20, 40};

// `scale`: screen px per level-0 px; `mpp`: µm per level-0 px (> 0).
inline double magnificationAt(double scale, double mpp) { return scale * kMicronsPerPixelAtOneX / mpp; }
inline double scaleForMagnification(double magnification, double mpp) {
  return magnification * mpp / kMicronsPerPixelAtOneX;
}
// "40×", "2.5×", "0.31×".
QString magnificationText(double magnification);

class SlideView;
// Zooms `view` about its centre to `magnification` of its slide; false (nothing changes) when the
// slide does not record its µm per pixel. The view's zoom limits apply (a 40× preset on a 10× scan
// stops at the view's largest zoom).
bool zoomToMagnification(SlideView& view, double magnification);

}  // namespace wsi::ui
