// meshStats: volume and area from vtkMassProperties, the centre-line length from z-slab centroids.
#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkMassProperties.h>
#include <vtkPoints.h>
#include <vtkTriangle.h>
#include <vtkTriangleFilter.h>

#include "core/mesh/VesselMesh.h"

namespace wsi {
namespace {

struct Facet {
  double c[3];
  double area;
};

std::vector<Facet> facets(vtkPolyData* mesh) {
  std::vector<Facet> out;
  vtkPoints* pts = mesh->GetPoints();
  vtkCellArray* polys = mesh->GetPolys();
  if (!pts || !polys) return out;
  out.reserve(size_t(polys->GetNumberOfCells()));
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
    if (n != 3) continue;
    double p[3][3];
    for (int i = 0; i < 3; ++i) pts->GetPoint(ids[i], p[i]);
    Facet f{};
    for (int d = 0; d < 3; ++d) f.c[d] = (p[0][d] + p[1][d] + p[2][d]) / 3.0;
    f.area = vtkTriangle::TriangleArea(p[0], p[1], p[2]);
    if (f.area > 0) out.push_back(f);
  }
  return out;
}

// The vessel's centre line through z: the surface is cut into slabs along z (one section thick when
// the mesh carries kSectionSpacingArray, else max(extent/32, three triangle sizes)), the area-weighted centroid of each
// slab's facets is a centre-line point, the line runs from the bottom plane through those points to the top plane.
double centreLineLength(const std::vector<Facet>& fs, double zmin, double zmax, double spacing) {
  const double extent = zmax - zmin;
  if (fs.empty() || !(extent > 0)) return 0;
  double area = 0;
  for (const Facet& f : fs) area += f.area;
  const double slab = spacing > 0 ? spacing : std::max(extent / 32.0, 3.0 * std::sqrt(area / double(fs.size())));
  const int nb = std::max(1, int(extent / slab));
  std::vector<double> w(size_t(nb), 0.0), cx(w), cy(w), cz(w);
  for (const Facet& f : fs) {
    const int b = std::clamp(int((f.c[2] - zmin) / extent * nb), 0, nb - 1);
    w[b] += f.area, cx[b] += f.area * f.c[0], cy[b] += f.area * f.c[1], cz[b] += f.area * f.c[2];
  }
  double length = 0, last[3] = {0, 0, 0};
  bool first = true;
  for (int b = 0; b < nb; ++b) {
    if (w[b] <= 0) continue;
    const double p[3] = {cx[b] / w[b], cy[b] / w[b], cz[b] / w[b]};
    if (first) length += p[2] - zmin, first = false;
    else length += std::sqrt(std::pow(p[0] - last[0], 2) + std::pow(p[1] - last[1], 2) + std::pow(p[2] - last[2], 2));
    std::copy(p, p + 3, last);
  }
  return length + (zmax - last[2]);
}

}  // namespace

MeshStats meshStats(vtkPolyData* mesh) {
  MeshStats s;
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfPolys() == 0) return s;
  auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
  tri->SetInputData(mesh);
  tri->Update();
  vtkPolyData* t = tri->GetOutput();
  auto mp = vtkSmartPointer<vtkMassProperties>::New();
  mp->SetInputData(t);
  mp->Update();
  s.volumeUm3 = mp->GetVolume();
  s.areaUm2 = mp->GetSurfaceArea();
  s.triangles = long(t->GetNumberOfPolys());
  double b[6];
  t->GetBounds(b);
  auto* spacing = vtkDoubleArray::SafeDownCast(mesh->GetFieldData()->GetArray(kSectionSpacingArray));
  const double dz = spacing && spacing->GetNumberOfTuples() > 0 ? spacing->GetValue(0) : 0.0;
  s.lengthUm = centreLineLength(facets(t), b[4], b[5], dz);
  return s;
}

}  // namespace wsi
