#pragma once
// The VTK side of the vessel analysis (core/vessel/VesselMorphometry.h): the lumen surface area
// from the 3D mesh, and the centre line as a vtkPolyData (one polyline per branch, point data
// "Radius", cell data "BranchId") for the 3D view and VTP export.
#include <string>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "core/common/Progress.h"
#include "core/lumen/RegisteredMasks.h"
#include "core/vessel/VesselMorphometry.h"

namespace wsi {

// Sets a.surface from the smoothed lumen surface (buildVesselSurface with the analysis's section
// thickness and µm/px; meshStats area). Leaves it NaN when there is no lumen. Cancelled.
void measureSurface(VesselAnalysis& a, const RegisteredMasks& masks, Progress& progress);

// Analysis units; z as the analysis has it (µm from section 1, or px at 1 µm/px), times `zScale`
// (the 3D view's presentation factor). Field data "WsiUnits" = "um" or "px".
vtkSmartPointer<vtkPolyData> centrelinePolyData(const VesselAnalysis& a, double zScale = 1);

// Writes the centre line as .vtp (through "<path>.part", then renamed). UsageError for another
// extension, IoError naming the path.
void writeCentrelineVtp(const VesselAnalysis& a, const std::string& path);

}  // namespace wsi
