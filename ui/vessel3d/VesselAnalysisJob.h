#pragma once
// The work behind the 3D dock's "Analyse" (core/vessel's morphometry of every ROI's registered
// lumen masks, the surface area from core/mesh, the centre line as a vtkPolyData for the view),
// run on a worker thread. Never throws: errors and cancellation are part of the result, which is
// handed to the GUI thread as an immutable value.
#include <memory>
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/common/Progress.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/vessel/VesselMorphometry.h"
#include "core/vessel/VesselParams.h"

namespace wsi::ui {

struct VesselAnalysisResults {
  std::vector<VesselAnalysis> rois;                       // one per ROI analysed, in the masks' order
  std::vector<vtkSmartPointer<vtkPolyData>> centrelines;  // [i] of rois[i]; empty polydata when it failed
  VesselAnalysisParams params;
  std::vector<const void*> maskData;  // the first mask pixel of each section analysed (out-of-date check)
  std::string error;                  // empty when every ROI was analysed (a vessel may still have failed)
  bool cancelled = false;
};

// The first-pixel pointers of every section of every ROI, in order: equal lists mean the same masks.
std::vector<const void*> maskIdentity(const std::vector<RegisteredMasks>& masks);

// `masks` are used read-only (the caller hands over copies or masks it no longer edits).
std::shared_ptr<const VesselAnalysisResults> analyseVessels(const std::vector<RegisteredMasks>& masks,
                                                            const VesselAnalysisParams& params, Progress& progress);

// Distance along the trunk (from its first point) and diameter at each trunk point, analysis units.
struct DiameterProfile {
  std::vector<double> distance, diameter;
};
DiameterProfile trunkDiameterProfile(const VesselAnalysis& a);

}  // namespace wsi::ui
