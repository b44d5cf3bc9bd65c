#pragma once
// The one line per ROI under the 3D view: volume, length and triangle count in readable units —
// locale digit grouping, µm³ up to a cubic millimetre and mm³ above, µm up to a centimetre and mm
// above, never e-notation; "px" when the slides do not record their µm per pixel.
#include <QString>

#include "core/mesh/VesselMesh.h"

namespace wsi::ui {

// `physical`: the masks know µm per pixel (else the mesh is in level-0 px and section thicknesses).
QString meshSummary(const QString& roi, const MeshStats& stats, bool physical);
QString volumeText(double um3, bool physical);
QString lengthText(double um, bool physical);

}  // namespace wsi::ui
