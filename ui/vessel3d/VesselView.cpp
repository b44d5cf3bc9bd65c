#include "ui/vessel3d/VesselView.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "ui/vessel3d/VtkOpenGLBridge.h"

namespace wsi::ui {

namespace {

constexpr double kMinZ = 0.1, kMaxZ = 10;

int sliderValue(double z) { return static_cast<int>(std::lround(100 * std::log10(std::clamp(z, kMinZ, kMaxZ)))); }

QWidget* column(QLabel* title, QWidget* view) {
  auto* w = new QWidget;
  auto* l = new QVBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  l->setSpacing(2);
  title->setAlignment(Qt::AlignCenter);
  l->addWidget(title);
  l->addWidget(view, 1);
  return w;
}

}  // namespace

VesselView::VesselView(QWidget* parent)
    : QWidget(parent), m_camera(vtkSmartPointer<vtkCamera>::New()), m_regView(new VtkOpenGLBridge),
      m_unregView(new VtkOpenGLBridge), m_regTitle(new QLabel(tr("Registered"))),
      m_unregTitle(new QLabel(tr("Unregistered"))) {
  m_regView->setObjectName(QStringLiteral("registeredView"));
  m_unregView->setObjectName(QStringLiteral("unregisteredView"));
  m_registered.attach(m_regView->renderWindow());
  m_unregistered.attach(m_unregView->renderWindow());
  for (VesselScene* s : {&m_registered, &m_unregistered}) {
    s->renderer()->SetActiveCamera(m_camera);
    s->renderer()->AddObserver(vtkCommand::StartEvent, this, &VesselView::onRenderStart);
  }
  m_camera->AddObserver(vtkCommand::ModifiedEvent, this, &VesselView::onCameraModified);

  auto* views = new QHBoxLayout;
  views->setContentsMargins(0, 0, 0, 0);
  m_unregColumn = column(m_unregTitle, m_unregView);
  views->addWidget(m_unregColumn, 1);
  views->addWidget(column(m_regTitle, m_regView), 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(createToolBar());
  layout->addLayout(views, 1);
  updateVisibility();
}

VesselView::~VesselView() {
  m_camera->RemoveAllObservers();
  m_registered.renderer()->RemoveAllObservers();
  m_unregistered.renderer()->RemoveAllObservers();
}

QWidget* VesselView::createToolBar() {
  auto* bar = new QWidget;
  auto* l = new QHBoxLayout(bar);
  l->setContentsMargins(0, 0, 0, 0);
  auto* reset = new QToolButton;
  reset->setText(tr("Reset camera"));
  reset->setToolTip(tr("Show the whole vessel again (left drag rotates, right drag or wheel zooms, middle drag pans)"));
  connect(reset, &QToolButton::clicked, this, &VesselView::resetCamera);
  auto* shot = new QToolButton;
  shot->setText(tr("Screenshot…"));
  connect(shot, &QToolButton::clicked, this, &VesselView::saveScreenshotDialog);
  m_beforeAfterBox = new QCheckBox(tr("Before/after"));
  m_beforeAfterBox->setToolTip(tr("Show the unregistered stack beside the registered one"));
  connect(m_beforeAfterBox, &QCheckBox::toggled, this, &VesselView::setBeforeAfter);
  m_planesBox = new QCheckBox(tr("Sections"));
  m_planesBox->setToolTip(tr("Show the registered ROI image of each section as a plane"));
  m_planesBox->setEnabled(false);
  connect(m_planesBox, &QCheckBox::toggled, this, &VesselView::setSectionPlanesVisible);
  m_zSlider = new QSlider(Qt::Horizontal);
  m_zSlider->setRange(sliderValue(kMinZ), sliderValue(kMaxZ));
  m_zSlider->setValue(0);
  m_zSlider->setToolTip(tr("Stretch or compress the stack in z"));
  m_zLabel = new QLabel;
  connect(m_zSlider, &QSlider::valueChanged, this, [this](int v) { setZScale(std::pow(10.0, v / 100.0)); });
  l->addWidget(reset);
  l->addWidget(shot);
  l->addWidget(m_beforeAfterBox);
  l->addWidget(m_planesBox);
  l->addStretch();
  l->addWidget(new QLabel(tr("Z scale")));
  l->addWidget(m_zSlider, 1);
  l->addWidget(m_zLabel);
  m_zLabel->setText(tr("×%1").arg(m_zScale, 0, 'f', 2));
  return bar;
}

void VesselView::setSurfaces(std::vector<VesselSurface> registered, std::vector<VesselSurface> unregistered) {
  m_registered.setSurfaces(registered);
  m_unregistered.setSurfaces(unregistered);
  updateVisibility();
  resetCamera();
}

void VesselView::setSectionPlanes(const std::vector<SectionPlane>& planes) {
  m_registered.setPlanes(planes);
  if (!planes.empty()) m_planesBox->setEnabled(true);
  m_regView->requestRender();
}

void VesselView::setCentrelines(const std::vector<CentrelineShape>& lines) {
  m_registered.setCentrelines(lines);
  m_regView->requestRender();
}

void VesselView::setSectionPlanesAvailable(bool on) { m_planesBox->setEnabled(on); }

bool VesselView::sectionPlanesVisible() const { return m_planesBox->isChecked(); }

void VesselView::setSectionPlanesVisible(bool on) {
  if (m_planesBox->isChecked() != on) {
    m_planesBox->setChecked(on);  // toggled() comes back here
    return;
  }
  m_registered.setPlanesVisible(on);
  m_regView->requestRender();
  Q_EMIT sectionPlanesToggled(on);
}

void VesselView::setBeforeAfter(bool on) {
  m_beforeAfter = on;
  if (m_beforeAfterBox->isChecked() != on) m_beforeAfterBox->setChecked(on);
  updateVisibility();
  resetCamera();
}

void VesselView::updateVisibility() {
  const bool both = m_beforeAfter;
  m_unregColumn->setVisible(both);
  m_regTitle->setVisible(both);
  m_beforeAfterBox->setEnabled(m_unregistered.hasSurfaces() || m_beforeAfter);
}

void VesselView::setZScale(double s) {
  s = std::clamp(s, kMinZ, kMaxZ);
  if (std::abs(s - m_zScale) < 1e-9) return;
  m_zScale = s;
  m_registered.setZScale(s);
  m_unregistered.setZScale(s);
  const QSignalBlocker block(m_zSlider);
  m_zSlider->setValue(sliderValue(s));
  m_zLabel->setText(tr("×%1").arg(s, 0, 'f', 2));
  double b[6];  // keep the user's view direction, fit the stretched vessel again
  if (unionBounds(b)) m_registered.renderer()->ResetCamera(b);
  m_regView->requestRender();
  m_unregView->requestRender();
  Q_EMIT zScaleChanged(s);
}

bool VesselView::unionBounds(double out[6]) const {
  double a[6], b[6];
  const bool hasA = m_registered.bounds(a);
  const bool hasB = m_beforeAfter && m_unregistered.bounds(b);
  if (!hasA && !hasB) return false;
  if (!hasA) std::copy_n(b, 6, a);
  for (int i = 0; i < 6; ++i) out[i] = a[i];
  if (hasA && hasB)
    for (int i = 0; i < 3; ++i) {
      out[2 * i] = std::min(a[2 * i], b[2 * i]);
      out[2 * i + 1] = std::max(a[2 * i + 1], b[2 * i + 1]);
    }
  return true;
}

void VesselView::resetCamera() {
  double b[6];
  // From the slide's top edge (x to the right, z = the stack upwards), then obliquely from above
  // so that both the vessel's course through the sections and its cross-section are visible.
  m_camera->SetFocalPoint(0, 0, 0);
  m_camera->SetPosition(0, -1, 0);
  m_camera->SetViewUp(0, 0, 1);
  if (unionBounds(b)) {
    m_camera->Elevation(25);
    m_camera->Azimuth(-20);
    m_camera->OrthogonalizeViewUp();
    m_registered.renderer()->ResetCamera(b);
  }
  m_regView->requestRender();
  m_unregView->requestRender();
}

void VesselView::onRenderStart(vtkObject* caller, unsigned long, void*) {
  // Both views share the camera: clip against everything either of them shows.
  double b[6];
  if (!unionBounds(b)) return;
  m_inClipping = true;
  static_cast<vtkRenderer*>(caller)->ResetCameraClippingRange(b);
  m_inClipping = false;
}

void VesselView::onCameraModified(vtkObject*, unsigned long, void*) {
  if (m_inClipping) return;
  m_regView->requestRender();
  if (m_beforeAfter) m_unregView->requestRender();
}

QImage VesselView::grabImage() {
  const QImage reg = m_regView->grabFramebuffer();
  if (!m_beforeAfter) return reg;
  const QImage unreg = m_unregView->grabFramebuffer();
  QImage both(unreg.width() + reg.width() + 4, std::max(unreg.height(), reg.height()), QImage::Format_RGB32);
  both.fill(palette().window().color());
  QPainter p(&both);
  p.drawImage(0, 0, unreg);
  p.drawImage(unreg.width() + 4, 0, reg);
  return both;
}

bool VesselView::saveScreenshot(const QString& path) { return grabImage().save(path, "PNG"); }

void VesselView::saveScreenshotDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save 3D view"), QString(), tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) path += QStringLiteral(".png");
  if (!saveScreenshot(path)) QMessageBox::warning(this, tr("Screenshot"), tr("Could not write %1.").arg(path));
}

}  // namespace wsi::ui
