#pragma once
// QuPath annotations in (core/export/GeoJson.h): one GeoJSON file per slide, matched to the slide by
// its name (section-03.geojson or section-03.tif.geojson for section-03.tif). Rectangles on the
// reference slide become ROI boxes; polygons on any slide become the lumen masks of the ROI that
// holds them, for that slide's section of the result. Runs on a worker (roiFrame opens the slides).
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "core/common/Progress.h"
#include "core/register/StackRegistrar.h"
#include "ui/session/SessionTypes.h"

namespace wsi::ui {

class CoreJob;

struct GeoImportRequest {
  std::shared_ptr<const StackRegistration> registration;  // null: ROI boxes only
  std::vector<std::string> slides;                        // without a registration: the stack's slides
  std::string referenceSlide;                             // where ROI boxes are drawn
  QStringList files;
};

struct GeoImportOutcome {
  std::shared_ptr<const StackRegistration> registration;
  std::vector<RoiSpec> rois;      // rectangles of the reference slide
  std::vector<LumenEntry> lumen;  // one per ROI that got an outline (origin Imported)
  QString report;                 // one line per file, then what was ignored
  QString error;
  bool cancelled = false;
};

// The slide of `slides` a GeoJSON file belongs to (by name), -1 when none.
int slideForGeoJson(const QString& file, const std::vector<std::string>& slides);
GeoImportOutcome importGeoJson(const GeoImportRequest& request, Progress& progress);  // throws IoError

class GeoJsonImportJob : public QObject {
  Q_OBJECT
 public:
  explicit GeoJsonImportJob(QObject* parent = nullptr);
  ~GeoJsonImportJob() override;
  bool start(GeoImportRequest request);
  bool isRunning() const;
  void cancel();

 Q_SIGNALS:
  void finished(const std::shared_ptr<const GeoImportOutcome>& outcome);

 private:
  CoreJob* m_job;
};

}  // namespace wsi::ui
