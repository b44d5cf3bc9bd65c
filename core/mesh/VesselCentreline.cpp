#include "core/mesh/VesselCentreline.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyLine.h>
#include <vtkStringArray.h>

#include "core/common/Error.h"
#include "core/mesh/VesselMesh.h"

namespace wsi {

void measureSurface(VesselAnalysis& a, const RegisteredMasks& masks, Progress& progress) {
  RegisteredMasks m = masks;
  m.mppX = a.units.micrometres ? a.mppX : 0;
  m.mppY = a.units.micrometres ? a.mppY : 0;
  MeshParams p;
  p.sectionThicknessUm = a.sectionThicknessUm;
  const vtkSmartPointer<vtkPolyData> mesh = buildVesselSurface(m, p, progress);
  if (mesh->GetNumberOfPoints() == 0) return;
  a.surface = meshStats(mesh).areaUm2;
}

vtkSmartPointer<vtkPolyData> centrelinePolyData(const VesselAnalysis& a, double zScale) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName("Radius");
  auto branchId = vtkSmartPointer<vtkIntArray>::New();
  branchId->SetName("BranchId");
  for (const auto& b : a.branches) {
    if (b.points.size() < 2) continue;
    lines->InsertNextCell(vtkIdType(b.points.size()));
    for (const auto& p : b.points) {
      lines->InsertCellPoint(points->InsertNextPoint(p.position.x(), p.position.y(), p.position.z() * zScale));
      radius->InsertNextValue(p.radius);
    }
    branchId->InsertNextValue(b.id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->SetActiveScalars("Radius");
  poly->GetCellData()->AddArray(branchId);
  auto units = vtkSmartPointer<vtkStringArray>::New();
  units->SetName("WsiUnits");
  units->InsertNextValue(a.units.micrometres ? "um" : "px");
  poly->GetFieldData()->AddArray(units);
  return poly;
}

void writeCentrelineVtp(const VesselAnalysis& a, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".vtp") throw UsageError(path, "the centre line is written as .vtp");
  const std::string part = path + ".part.vtp";
  writeMesh(centrelinePolyData(a), part);
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::filesystem::remove(part, ec);
    throw IoError(path, "cannot write the centre line");
  }
}

}  // namespace wsi
