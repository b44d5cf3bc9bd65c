#include "ui/vessel3d/VesselDock.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include "core/common/Progress.h"
#include "core/mesh/VesselMesh.h"
#include "ui/common/CoreJob.h"
#include "ui/roi/RoiModel.h"
#include "ui/vessel3d/ExportPaths.h"
#include "ui/vessel3d/LumenSegmentRunner.h"
#include "ui/vessel3d/MeshSummary.h"
#include "ui/vessel3d/VesselAnalysisPanel.h"
#include "ui/vessel3d/VesselView.h"

namespace wsi::ui {

VesselDock::VesselDock(QWidget* parent)
    : QWidget(parent), m_view(new VesselView), m_debounce(new QTimer(this)),
      m_build(new CoreJob(QStringLiteral("mesh"), this)), m_segmenter(new LumenSegmentRunner(this)),
      m_analysis(new VesselAnalysisPanel) {
  m_debounce->setSingleShot(true);
  m_debounce->setInterval(300);
  connect(m_debounce, &QTimer::timeout, this, &VesselDock::startBuild);
  connect(m_build, &CoreJob::progress, this, &VesselDock::onProgress);
  // buildVesselMeshes reports its own errors and cancels; this only catches what escapes it
  connect(m_build, &CoreJob::failed, this, [this](const QString& message) {
    auto failed = std::make_shared<VesselMeshes>();
    failed->error = message.toStdString();
    onBuilt(failed);
  });
  connect(m_segmenter, &LumenSegmentRunner::progress, this, &VesselDock::onProgress);
  connect(m_segmenter, &LumenSegmentRunner::finished, this, &VesselDock::onSegmented);
  connect(m_view, &VesselView::sectionPlanesToggled, this, &VesselDock::onPlanesToggled);
  connect(m_analysis, &VesselAnalysisPanel::centrelinesChanged, m_view, &VesselView::setCentrelines);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(m_view);
  split->addWidget(m_analysis);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(split, 1);
  layout->addWidget(createControls());
  updateState();
}

VesselDock::~VesselDock() = default;  // m_build and m_segmenter cancel and wait

QWidget* VesselDock::createControls() {
  auto* w = new QWidget;
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  m_thickness = new QDoubleSpinBox;
  m_thickness->setRange(0.1, 1000);
  m_thickness->setDecimals(1);
  m_thickness->setValue(MeshParams{}.sectionThicknessUm);
  m_thickness->setSuffix(tr(" µm"));
  m_thickness->setToolTip(tr("Distance between consecutive sections"));
  connect(m_thickness, &QDoubleSpinBox::valueChanged, this, &VesselDock::scheduleBuild);
  connect(m_thickness, &QDoubleSpinBox::valueChanged, this, &VesselDock::updateAnalysisInputs);
  m_export = new QPushButton(tr("Export mesh…"));
  connect(m_export, &QPushButton::clicked, this, &VesselDock::exportDialog);
  m_segment = new QPushButton(tr("Segment lumen"));
  m_segment->setToolTip(tr("Find the lumen in every registered section (semi-automatic)"));
  connect(m_segment, &QPushButton::clicked, this, &VesselDock::segmentLumen);
  m_cancel = new QPushButton(tr("Cancel"));
  m_cancel->setToolTip(tr("Stop the lumen segmentation; the masks stay as they were"));
  connect(m_cancel, &QPushButton::clicked, this, &VesselDock::cancelSegmentation);
  m_progress = new QProgressBar;
  m_progress->setMaximumWidth(140);
  m_status = new QLabel;
  m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // one line per ROI, never widens the dock
  m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->addWidget(new QLabel(tr("Section thickness")));
  l->addWidget(m_thickness);
  l->addWidget(m_segment);
  l->addWidget(m_cancel);
  l->addWidget(m_export);
  l->addWidget(m_progress);
  l->addStretch();
  auto* column = new QWidget;
  auto* v = new QVBoxLayout(column);
  v->setContentsMargins(0, 0, 0, 0);
  v->addWidget(w);
  v->addWidget(m_status);
  return column;
}

void VesselDock::setInputs(std::vector<RegisteredMasks> masks, std::shared_ptr<const StackRegistration> registration,
                           std::vector<std::pair<std::string, QColor>> colours) {
  m_masks = std::move(masks);
  m_registration = std::move(registration);
  m_colours = std::move(colours);
  updateAnalysisInputs();
  scheduleBuild();
}

void VesselDock::updateAnalysisInputs() {
  if (m_analysis) m_analysis->setInputs(m_masks, m_thickness->value(), m_colours);
}

void VesselDock::setSectionThickness(double um) { m_thickness->setValue(um); }
double VesselDock::sectionThickness() const { return m_thickness->value(); }

bool VesselDock::isSegmenting() const { return m_segmenter->isRunning(); }

void VesselDock::segmentLumen() {
  if (!m_registration || isSegmenting()) return;
  m_segmenter->start(m_registration);
  m_progress->setRange(0, 0);
  m_status->setText(tr("Segmenting the lumen…"));
  updateState();
  Q_EMIT segmentationRunning(true);
}

void VesselDock::cancelSegmentation() {
  if (!isSegmenting()) return;
  m_segmenter->cancel();
  m_cancel->setEnabled(false);
  m_status->setText(tr("Cancelling the lumen segmentation…"));
}

QString VesselDock::statusText() const { return m_status->text(); }

void VesselDock::onSegmented(const std::shared_ptr<const LumenSegmentResult>& result) {
  updateState();
  if (!result->error.empty())
    m_status->setText(tr("The lumen could not be segmented: %1").arg(QString::fromStdString(result->error)));
  else if (result->cancelled) m_status->setText(tr("Lumen segmentation cancelled; the masks are as they were."));
  else m_status->setText(tr("Lumen segmented in %n ROI(s).", nullptr, static_cast<int>(result->masks.size())));
  Q_EMIT segmentationRunning(false);
  if (result->error.empty() && !result->cancelled) {
    m_lumenNotes.clear();
    for (size_t r = 0; r < result->masks.size() && r < result->reports.size(); ++r)
      for (size_t k = 0; k < result->reports[r].size(); ++k) {
        const LumenSectionReport& rep = result->reports[r][k];
        if (rep.status == LumenStatus::Ok) continue;
        const cv::Mat& mask = result->masks[r].sections[k];
        const QString what = rep.status == LumenStatus::Flagged
                                 ? QString::fromStdString(rep.flags.empty() ? std::string() : rep.flags.front())
                                 : tr("no lumen found");
        const QString roi = QString::fromStdString(result->masks[r].roiName);
        m_lumenNotes.push_back(
            {result->masks[r].roiName, k, mask.data, tr("%1 section %2: %3").arg(roi).arg(k + 1).arg(what)});
      }
    Q_EMIT lumenSegmented(result->masks, result->registration, result->notes);
  }
  Q_EMIT segmentationFinished();
}

void VesselDock::scheduleBuild() {
  m_debounce->start();
  updateState();
}

void VesselDock::startBuild() {
  if (m_building) {  // cancel the running build; onBuilt starts the new one
    m_build->cancel();
    m_pending = true;
    return;
  }
  if (m_masks.empty()) {
    m_meshes.reset();
    m_view->setSurfaces({}, {});
    updateState();
    Q_EMIT meshesReady();
    return;
  }
  std::vector<std::string> names;
  std::vector<std::vector<Transform>> toRef;
  if (m_registration) {
    for (const auto& roi : m_registration->rois) names.push_back(roi.name);
    toRef = m_registration->finalToRef;
  }
  MeshParams params;
  params.sectionThicknessUm = m_thickness->value();
  VesselMeshInput input = makeMeshInput(m_masks, names, toRef, params);
  if (m_registration && m_wantPlanes) {
    input.files = m_registration->files;
    input.planes = true;
  }
  m_building = true;
  m_buildingRoi.clear();
  m_progress->setRange(0, 0);
  m_status->setText(tr("Building the 3D surface…"));
  m_build->start([input = std::move(input)](Progress& progress) { return buildVesselMeshes(input, progress); },
                 [this](const std::shared_ptr<const VesselMeshes>& result) { onBuilt(result); });
  updateState();
}

void VesselDock::onBuilt(const std::shared_ptr<const VesselMeshes>& result) {
  m_building = false;
  if (m_pending) {
    m_pending = false;
    startBuild();
    return;
  }
  if (!result->cancelled) {
    m_meshes = result;
    showMeshes();
  }
  updateState();
  Q_EMIT meshesReady();
}

namespace {

// core/mesh's steps (MeshStep, by name in the progress detail), translated for the progress line.
QString meshStep(const QString& detail) {
  const std::optional<MeshStep> step = findName<MeshStep>(detail.toStdString());
  if (!step) return detail;
  switch (*step) {
    case MeshStep::StackingMasks: return VesselDock::tr("stacking the masks");
    case MeshStep::Surface: return VesselDock::tr("extracting the surface");
    case MeshStep::Smoothing: return VesselDock::tr("smoothing");
    case MeshStep::Decimation: return VesselDock::tr("simplifying");
    case MeshStep::Normals: return VesselDock::tr("shading");
  }
  return detail;
}

}  // namespace

void VesselDock::onProgress(ProgressStage stage, int done, int total, const QString& detail) {
  if (m_building && stage == ProgressStage::Vessel) {  // VesselMeshJob: one ROI after the other
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(done);
    m_buildingRoi = detail;
    if (!detail.isEmpty()) m_status->setText(tr("Building the 3D surface of %1…").arg(detail));
  } else if (m_building && stage == ProgressStage::Mesh) {  // core/mesh: the steps of one ROI
    if (!detail.isEmpty())
      m_status->setText(m_buildingRoi.isEmpty()
                            ? tr("Building the 3D surface: %1…").arg(meshStep(detail))
                            : tr("Building the 3D surface of %1: %2…").arg(m_buildingRoi, meshStep(detail)));
  } else if (m_building && stage == ProgressStage::Sections) {
    m_progress->setRange(0, std::max(1, total));
    m_progress->setValue(done);
    m_status->setText(tr("Rendering the section images of %1…").arg(detail));
  } else if (isSegmenting() && total > 0) {
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    const QString file = QFileInfo(detail).fileName();  // core reports the slide's path
    m_status->setText(file.isEmpty()
                          ? tr("Segmenting the lumen…")
                          : tr("Segmenting the lumen: section %1 of %2 (%3)…").arg(done + 1).arg(total).arg(file));
  }
}

QColor VesselDock::colourFor(const std::string& roi, size_t index) const {
  for (const auto& [name, colour] : m_colours)
    if (name == roi && colour.isValid()) return colour;
  return RoiModel::paletteColour(index);  // the ROI boxes' palette
}

void VesselDock::onPlanesToggled(bool on) {
  m_wantPlanes = on;
  const bool havePlanes = m_meshes && !m_meshes->registered.empty() && !m_meshes->registered[0].planes.empty();
  if (on && !havePlanes && !m_masks.empty()) startBuild();
}

namespace {

std::vector<SectionPlane> toSectionPlanes(const VesselMeshes& meshes) {
  std::vector<SectionPlane> out;
  for (const auto& m : meshes.registered)
    for (const auto& p : m.planes) {
      if (p.rgb.empty()) continue;
      const QImage image(p.rgb.data, p.rgb.cols, p.rgb.rows, static_cast<qsizetype>(p.rgb.step), QImage::Format_RGB888);
      out.push_back({image.copy(), QRectF(p.rectUm.x, p.rectUm.y, p.rectUm.width, p.rectUm.height), p.zUm});
    }
  return out;
}

}  // namespace

void VesselDock::showMeshes() {
  std::vector<VesselSurface> reg, unreg;
  QStringList lines;
  for (size_t i = 0; i < m_meshes->registered.size(); ++i) {
    const RoiMesh& m = m_meshes->registered[i];
    const QString name = QString::fromStdString(m.roiName);
    reg.push_back({name, colourFor(m.roiName, i), m.mesh});
    if (m.stats.triangles == 0) lines << tr("%1: no lumen in the masks").arg(name);
    else lines << meshSummary(name, m.stats, physicalUnits(m.roiName));
  }
  for (size_t i = 0; i < m_meshes->unregistered.size(); ++i) {
    const RoiMesh& m = m_meshes->unregistered[i];
    unreg.push_back({QString::fromStdString(m.roiName), colourFor(m.roiName, i), m.mesh});
  }
  if (!m_meshes->error.empty())
    lines << tr("The 3D surface could not be built: %1").arg(QString::fromStdString(m_meshes->error));
  lines << lumenNotes();
  m_view->setSurfaces(std::move(reg), std::move(unreg));
  m_view->setSectionPlanes(toSectionPlanes(*m_meshes));
  m_status->setText(lines.join(QLatin1Char('\n')));
}

bool VesselDock::physicalUnits(const std::string& roi) const {
  for (const RegisteredMasks& m : m_masks)
    if (m.roiName == roi) return m.mppX > 0 && m.mppY > 0;
  return false;
}

QStringList VesselDock::lumenNotes() const {
  QStringList out;
  for (const LumenNote& n : m_lumenNotes)
    for (const RegisteredMasks& m : m_masks)
      if (m.roiName == n.roi && n.section < m.sections.size() && m.sections[n.section].data == n.mask) out << n.text;
  return out;
}

void VesselDock::updateState() {
  const bool hasMesh = m_meshes && !m_meshes->registered.empty();
  m_export->setEnabled(hasMesh && !m_building);
  m_view->setSectionPlanesAvailable(hasMesh && m_registration && !m_registration->files.empty());
  const bool segmenting = isSegmenting();
  m_progress->setVisible(m_building || segmenting);
  m_segment->setVisible(m_registration != nullptr);
  m_segment->setText(m_masks.empty() ? tr("Segment lumen") : tr("Segment again"));
  m_segment->setToolTip(m_masks.empty() ? tr("Find the lumen in every registered section (semi-automatic)")
                                        : tr("Segment every ROI again; the masks, including edits, are replaced"));
  m_segment->setEnabled(!m_building && !segmenting);
  m_cancel->setVisible(segmenting);
  m_cancel->setEnabled(segmenting);
  if (!m_building && !segmenting && m_masks.empty())
    m_status->setText(m_registration ? tr("No lumen masks yet: segment or import them to see the vessel in 3D.")
                                     : tr("Register the stack and add lumen masks to see the vessel in 3D."));
}

QStringList VesselDock::exportMeshes(const QString& path) const {
  QStringList written;
  if (!m_meshes) return written;
  std::vector<const RoiMesh*> meshes;
  for (const auto& m : m_meshes->registered)
    if (m.mesh && m.mesh->GetNumberOfPoints() > 0) meshes.push_back(&m);
  for (const RoiMesh* m : meshes) {
    const QString file = meshes.size() == 1 ? path : perRoiPath(path, m->roiName);
    writeMesh(m->mesh, file.toStdString());
    written << file;
  }
  return written;
}

void VesselDock::exportDialog() {
  QString filter;
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export mesh"), QString(),
      tr("STL (*.stl);;PLY (*.ply);;VTK XML polydata (*.vtp);;Wavefront OBJ (*.obj)"), &filter);
  if (path.isEmpty()) return;
  path = withFilterSuffix(path, filter);
  try {
    const QStringList files = exportMeshes(path);
    m_status->setText(tr("Exported %n mesh file(s): %1", nullptr, static_cast<int>(files.size()))
                          .arg(files.join(QStringLiteral(", "))));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export mesh"),
                         tr("The mesh could not be written: %1").arg(QString::fromUtf8(e.what())));
  }
}

}  // namespace wsi::ui
