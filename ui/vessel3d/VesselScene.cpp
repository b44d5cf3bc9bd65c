#include "ui/vessel3d/VesselScene.h"

#include <algorithm>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

namespace wsi::ui {

namespace {

vtkSmartPointer<vtkActor> surfaceActor(const VesselSurface& s, int index) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(s.mesh);
  mapper->ScalarVisibilityOff();
  // Overlapping ROIs often hold the same lumen: coincident surfaces would z-fight (speckles);
  // a depth offset per ROI lets the later one win cleanly.
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(0, -4.0 * index);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const QColor c = s.colour.isValid() ? s.colour : QColor(220, 80, 80);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(c.redF(), c.greenF(), c.blueF());
  p->SetSpecular(0.25);
  p->SetSpecularPower(20);
  p->SetDiffuse(0.8);
  p->SetAmbient(0.15);
  return actor;
}

// A quad with texture coordinates; image row 0 lies at rectUm.top() (the mesh's y grows with the row).
vtkSmartPointer<vtkActor> planeActor(const SectionPlane& plane) {
  const QRectF r = plane.rectUm;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(r.left(), r.top(), plane.zUm);
  points->InsertNextPoint(r.right(), r.top(), plane.zUm);
  points->InsertNextPoint(r.right(), r.bottom(), plane.zUm);
  points->InsertNextPoint(r.left(), r.bottom(), plane.zUm);
  auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
  tcoords->SetNumberOfComponents(2);
  const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& t : uv) tcoords->InsertNextTuple(t);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType quad[4] = {0, 1, 2, 3};
  cells->InsertNextCell(4, quad);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetPointData()->SetTCoords(tcoords);

  const QImage rgb = plane.image.convertToFormat(QImage::Format_RGB888);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(rgb.width(), rgb.height(), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < rgb.height(); ++y)
    std::copy_n(rgb.constScanLine(y), 3 * rgb.width(), dst + static_cast<size_t>(3 * rgb.width()) * y);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();

  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->SetOpacity(0.45);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

vtkSmartPointer<vtkActor> lineActor(const CentrelineShape& s) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(s.line);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // The ROI's colour lightened: the line must stand out inside the translucent surface.
  const QColor c = (s.colour.isValid() ? s.colour : QColor(220, 80, 80)).lighter(170);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(c.redF(), c.greenF(), c.blueF());
  p->SetLineWidth(3);
  p->RenderLinesAsTubesOn();
  p->SetLighting(false);
  return actor;
}

vtkSmartPointer<vtkActor> branchPointActor(const CentrelineShape& s) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& b : s.branchPoints)
    verts->InsertNextCell(1, std::array<vtkIdType, 1>{points->InsertNextPoint(b.data())}.data());
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(1.0, 0.85, 0.1);  // yellow: a branch point on any ROI colour
  p->SetPointSize(12);
  p->RenderPointsAsSpheresOn();
  return actor;
}

}  // namespace

VesselScene::VesselScene() : m_renderer(vtkSmartPointer<vtkRenderer>::New()) {
  m_renderer->SetBackground(0.12, 0.13, 0.16);
  m_renderer->SetBackground2(0.30, 0.32, 0.38);
  m_renderer->GradientBackgroundOn();
}

VesselScene::~VesselScene() = default;

vtkRenderer* VesselScene::renderer() const { return m_renderer; }

void VesselScene::attach(vtkRenderWindow* window) { window->AddRenderer(m_renderer); }

void VesselScene::applyScale(vtkActor* actor) const { actor->SetScale(1, 1, m_zScale); }

void VesselScene::setSurfaces(const std::vector<VesselSurface>& surfaces) {
  for (auto& a : m_surfaces) m_renderer->RemoveActor(a);
  m_surfaces.clear();
  for (const auto& s : surfaces) {
    if (!s.mesh || s.mesh->GetNumberOfPoints() == 0) continue;
    auto actor = surfaceActor(s, static_cast<int>(m_surfaces.size()));
    applyScale(actor);
    m_renderer->AddActor(actor);
    m_surfaces.push_back(actor);
  }
  applySurfaceOpacity();
}

void VesselScene::applySurfaceOpacity() {
  for (auto& a : m_surfaces) a->GetProperty()->SetOpacity(m_centrelines.empty() ? 1.0 : 0.35);
}

void VesselScene::setCentrelines(const std::vector<CentrelineShape>& lines) {
  for (auto& a : m_centrelines) m_renderer->RemoveActor(a);
  m_centrelines.clear();
  for (const auto& s : lines) {
    if (s.line && s.line->GetNumberOfPoints() > 0) m_centrelines.push_back(lineActor(s));
    if (!s.branchPoints.empty()) m_centrelines.push_back(branchPointActor(s));
  }
  for (auto& a : m_centrelines) {
    applyScale(a);
    m_renderer->AddActor(a);
  }
  applySurfaceOpacity();
}

void VesselScene::setPlanes(const std::vector<SectionPlane>& planes) {
  for (auto& a : m_planes) m_renderer->RemoveActor(a);
  m_planes.clear();
  for (const auto& p : planes) {
    if (p.image.isNull() || p.rectUm.isEmpty()) continue;
    auto actor = planeActor(p);
    applyScale(actor);
    actor->SetVisibility(m_planesVisible);
    m_renderer->AddActor(actor);
    m_planes.push_back(actor);
  }
}

void VesselScene::setPlanesVisible(bool on) {
  m_planesVisible = on;
  for (auto& a : m_planes) a->SetVisibility(on);
}

void VesselScene::setZScale(double s) {
  m_zScale = s;
  for (auto& a : m_surfaces) applyScale(a);
  for (auto& a : m_planes) applyScale(a);
  for (auto& a : m_centrelines) applyScale(a);
}

long VesselScene::triangleCount() const {
  long n = 0;
  for (const auto& a : m_surfaces)
    n += static_cast<long>(vtkPolyData::SafeDownCast(a->GetMapper()->GetInput())->GetNumberOfPolys());
  return n;
}

bool VesselScene::bounds(double out[6]) const {
  m_renderer->ComputeVisiblePropBounds(out);
  return out[0] <= out[1];
}

}  // namespace wsi::ui
