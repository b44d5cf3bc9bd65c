#pragma once
// Synthetic vessel surfaces for the 3D view tests and the frame benchmark: a tube (triangulated)
// around a curved centre line running through the stack in z, coordinates in µm.
#include <cmath>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkTubeFilter.h>

namespace wsi::test {

// `sides` × `steps` quads (× 2 triangles) plus the caps; 100k triangles ≈ sides 100, steps 500.
inline vtkSmartPointer<vtkPolyData> syntheticVessel(double shiftX = 0, int sides = 24, int steps = 60,
                                                    double wiggle = 30) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(steps + 1);
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    points->InsertNextPoint(200 + shiftX + wiggle * std::sin(6.0 * t), 150 + wiggle * std::cos(4.0 * t), 120 * t);
    line->InsertCellPoint(i);
  }
  auto centre = vtkSmartPointer<vtkPolyData>::New();
  centre->SetPoints(points);
  centre->SetLines(line);
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputData(centre);
  tube->SetRadius(25);
  tube->SetNumberOfSides(sides);
  tube->CappingOn();
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputConnection(tube->GetOutputPort());
  tri->Update();
  vtkSmartPointer<vtkPolyData> out = tri->GetOutput();
  return out;
}

}  // namespace wsi::test
