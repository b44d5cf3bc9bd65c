#pragma once
// What one 3D view shows: a VTK renderer with one surface actor per ROI (and optional textured
// section planes), scaled in z by the view's z-scale. No Qt widget here; VesselView owns the
// bridge widget that draws it.
#include <QColor>
#include <QImage>
#include <QRectF>
#include <QString>
#include <array>
#include <vector>

#include <vtkSmartPointer.h>

class vtkActor;
class vtkCamera;
class vtkPolyData;
class vtkRenderer;
class vtkRenderWindow;

namespace wsi::ui {

// One ROI's surface; the mesh is in µm and must not be modified after it is handed over.
struct VesselSurface {
  QString name;
  QColor colour;
  vtkSmartPointer<vtkPolyData> mesh;
};

// A registered ROI image placed at height zUm, covering rectUm in x/y (µm, mesh coordinates).
struct SectionPlane {
  QImage image;
  QRectF rectUm;
  double zUm = 0;
};

// One ROI's centre line (analysis units = mesh coordinates at z-scale 1) and its branch points,
// drawn inside its surface (the surfaces turn translucent while a centre line is shown).
struct CentrelineShape {
  QColor colour;
  vtkSmartPointer<vtkPolyData> line;                // polylines (core/mesh/VesselCentreline.h)
  std::vector<std::array<double, 3>> branchPoints;  // drawn as spheres
};

class VesselScene {
 public:
  VesselScene();
  ~VesselScene();
  VesselScene(const VesselScene&) = delete;
  VesselScene& operator=(const VesselScene&) = delete;

  vtkRenderer* renderer() const;
  void attach(vtkRenderWindow* window);

  void setSurfaces(const std::vector<VesselSurface>& surfaces);
  void setPlanes(const std::vector<SectionPlane>& planes);
  void setPlanesVisible(bool on);
  void setCentrelines(const std::vector<CentrelineShape>& lines);
  bool hasCentrelines() const { return !m_centrelines.empty(); }
  void setZScale(double s);
  bool hasSurfaces() const { return !m_surfaces.empty(); }
  long triangleCount() const;
  // Bounds of everything visible (after the z-scale); false when the scene is empty.
  bool bounds(double out[6]) const;

 private:
  void applyScale(vtkActor* actor) const;
  void applySurfaceOpacity();

  vtkSmartPointer<vtkRenderer> m_renderer;
  std::vector<vtkSmartPointer<vtkActor>> m_surfaces;
  std::vector<vtkSmartPointer<vtkActor>> m_planes;
  std::vector<vtkSmartPointer<vtkActor>> m_centrelines;  // lines and branch points
  double m_zScale = 1;
  bool m_planesVisible = false;
};

}  // namespace wsi::ui
