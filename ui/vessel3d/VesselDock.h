#pragma once
// The "3D vessel" panel: the VesselView plus what feeds it. Given the lumen masks and the
// registration, it builds the surfaces on a worker thread (debounced: edits in a row make one
// rebuild, a newer request cancels the running one), shows progress and the mesh figures, and
// exports the meshes; below the view the vessel analysis (VesselAnalysisPanel). Section thickness is editable (default
// 4 µm). Knows nothing of MainWindow: Vessel3DDocks wires it.
#include <QColor>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/lumen/RegisteredMasks.h"
#include "core/register/StackRegistrar.h"
#include "ui/vessel3d/VesselMeshJob.h"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace wsi::ui {

class CoreJob;
class LumenSegmentRunner;
class VesselAnalysisPanel;
class VesselView;
struct LumenSegmentResult;

class VesselDock : public QWidget {
  Q_OBJECT
 public:
  explicit VesselDock(QWidget* parent = nullptr);
  ~VesselDock() override;

  // New masks and/or registration: rebuilds the surfaces shortly after (coalesced). `colours`
  // maps ROI names to their colours (ROIs not listed get a palette colour).
  void setInputs(std::vector<RegisteredMasks> masks, std::shared_ptr<const StackRegistration> registration,
                 std::vector<std::pair<std::string, QColor>> colours = {});
  void setSectionThickness(double um);
  double sectionThickness() const;
  // "Segment lumen" (offered with a registration; "Segment again" when masks exist): core/lumen's
  // semi-automatic segmentation of every ROI on a worker, with Cancel; the result comes back
  // through lumenSegmented(), the sections it flags are listed in the status text.
  void segmentLumen();
  void cancelSegmentation();
  bool isSegmenting() const;
  QPushButton* segmentButton() const { return m_segment; }
  QPushButton* cancelButton() const { return m_cancel; }
  QString statusText() const;

  VesselView* view() const { return m_view; }
  VesselAnalysisPanel* analysis() const { return m_analysis; }
  std::shared_ptr<const VesselMeshes> meshes() const { return m_meshes; }
  bool isBuilding() const { return m_building; }
  // Writes every registered mesh: `path` as given for one ROI, `name_<roi>.ext` for several.
  // Returns the files written; throws IoError/UsageError from writeMesh.
  QStringList exportMeshes(const QString& path) const;

 Q_SIGNALS:
  void meshesReady();  // a build finished (successfully or not) and the view shows it
  // For the session: the masks, the registration they were segmented for, and per ROI and section
  // what the segmentation says.
  void lumenSegmented(const std::vector<RegisteredMasks>& masks,
                      const std::shared_ptr<const StackRegistration>& forRegistration,
                      const std::vector<std::vector<std::string>>& notes);
  void segmentationRunning(bool running);
  void segmentationFinished();  // also after an error or a cancel

 private:
  QWidget* createControls();
  void scheduleBuild();
  void startBuild();
  void onBuilt(const std::shared_ptr<const VesselMeshes>& result);
  void onProgress(ProgressStage stage, int done, int total, const QString& detail);
  void onSegmented(const std::shared_ptr<const LumenSegmentResult>& result);
  void showMeshes();
  QStringList lumenNotes() const;
  void onPlanesToggled(bool on);
  void updateState();
  void updateAnalysisInputs();
  void exportDialog();
  QColor colourFor(const std::string& roi, size_t index) const;
  bool physicalUnits(const std::string& roi) const;  // its masks know µm per pixel

  VesselView* m_view = nullptr;
  QDoubleSpinBox* m_thickness = nullptr;
  QPushButton* m_export = nullptr;
  QPushButton* m_segment = nullptr;
  QPushButton* m_cancel = nullptr;
  QString m_buildingRoi;  // the ROI whose surface is being built (progress text)
  QProgressBar* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QTimer* m_debounce = nullptr;
  CoreJob* m_build = nullptr;  // the surfaces (buildVesselMeshes)
  LumenSegmentRunner* m_segmenter = nullptr;
  VesselAnalysisPanel* m_analysis = nullptr;  // centre line, diameter chart, figures (below the view)

  std::vector<RegisteredMasks> m_masks;
  std::shared_ptr<const StackRegistration> m_registration;
  std::vector<std::pair<std::string, QColor>> m_colours;
  std::shared_ptr<const VesselMeshes> m_meshes;
  bool m_building = false;
  bool m_pending = false;     // inputs changed while a build was running
  bool m_wantPlanes = false;  // the section planes were asked for: every build renders them
  // Sections the last segmentation flagged (leak, implausible) or found nothing in, shown under the
  // mesh figures while the mask shown is still the one segmented (`mask`: its pixel data).
  struct LumenNote {
    std::string roi;
    size_t section = 0;
    const void* mask = nullptr;
    QString text;
  };
  std::vector<LumenNote> m_lumenNotes;
};

}  // namespace wsi::ui
