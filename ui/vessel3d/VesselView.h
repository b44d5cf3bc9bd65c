#pragma once
// The 3D vessel view: the registered surfaces (one per ROI) in a VTK view, and in before/after
// mode the unregistered ones beside them (the same masks with identity transforms), both views
// sharing one camera. Rotate/pan/zoom with the mouse (trackball), reset camera, z-scale slider
// (scales the actors in z), optional section planes, screenshot to PNG.
#include <QWidget>
#include <vector>

#include <vtkSmartPointer.h>

#include "ui/vessel3d/VesselScene.h"

class QCheckBox;
class QLabel;
class QSlider;
class QToolButton;
class vtkCamera;
class vtkObject;

namespace wsi::ui {

class VtkOpenGLBridge;

class VesselView : public QWidget {
  Q_OBJECT
 public:
  explicit VesselView(QWidget* parent = nullptr);
  ~VesselView() override;

  // Replaces what is shown and resets the camera. `unregistered` may be empty (no before/after).
  void setSurfaces(std::vector<VesselSurface> registered, std::vector<VesselSurface> unregistered = {});
  void setSectionPlanes(const std::vector<SectionPlane>& planes);  // registered view only
  void setSectionPlanesVisible(bool on);
  // The analysis's centre lines in the registered view (empty: none; the surfaces opaque again).
  void setCentrelines(const std::vector<CentrelineShape>& lines);
  bool hasCentrelines() const { return m_registered.hasCentrelines(); }
  bool sectionPlanesVisible() const;
  void setSectionPlanesAvailable(bool on);  // enables the "Sections" box (planes may come later)
  void setBeforeAfter(bool on);
  bool beforeAfter() const { return m_beforeAfter; }
  bool hasUnregistered() const { return m_unregistered.hasSurfaces(); }
  void setZScale(double s);  // 0.1 … 10
  double zScale() const { return m_zScale; }
  void resetCamera();
  long triangleCount() const { return m_registered.triangleCount(); }

  // What the visible views show (side by side in before/after mode); renders them now.
  QImage grabImage();
  bool saveScreenshot(const QString& path);
  void saveScreenshotDialog();

  VtkOpenGLBridge* registeredView() const { return m_regView; }
  VtkOpenGLBridge* unregisteredView() const { return m_unregView; }

 Q_SIGNALS:
  void zScaleChanged(double s);
  void sectionPlanesToggled(bool on);  // the user asked for (or hid) the section planes

 private:
  QWidget* createToolBar();
  void onCameraModified(vtkObject*, unsigned long, void*);
  void onRenderStart(vtkObject* caller, unsigned long, void*);
  void updateVisibility();
  bool unionBounds(double out[6]) const;

  VesselScene m_registered;
  VesselScene m_unregistered;
  vtkSmartPointer<vtkCamera> m_camera;
  VtkOpenGLBridge* m_regView = nullptr;
  VtkOpenGLBridge* m_unregView = nullptr;
  QLabel* m_regTitle = nullptr;
  QWidget* m_unregColumn = nullptr;
  QLabel* m_unregTitle = nullptr;
  QSlider* m_zSlider = nullptr;
  QLabel* m_zLabel = nullptr;
  QCheckBox* m_beforeAfterBox = nullptr;
  QCheckBox* m_planesBox = nullptr;
  double m_zScale = 1;
  bool m_beforeAfter = false;
  bool m_inClipping = false;  // the clipping-range reset at render start modifies the camera
};

}  // namespace wsi::ui
