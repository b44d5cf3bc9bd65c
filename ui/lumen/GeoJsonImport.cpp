#include "ui/lumen/GeoJsonImport.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <map>

#include "core/export/GeoJson.h"
#include "core/lumen/RoiFrame.h"
#include "ui/common/CoreJob.h"

namespace wsi::ui {
namespace {

struct Text {
  Q_DECLARE_TR_FUNCTIONS(wsi::ui::GeoJsonImport)
};

QString name(const std::string& path) { return QFileInfo(QString::fromStdString(path)).fileName(); }

bool isRoiClass(const std::string& c) { return c == kRoiClass || c == "Region*" || c == "Region"; }

// The features of one file, sorted into ROI boxes and lumen outlines.
struct FileShapes {
  int slide = -1;
  std::vector<RoiSpec> boxes;
  std::vector<std::pair<std::string, std::vector<cv::Point2d>>> outlines;  // (feature name, ring)
  int ignored = 0;
};

FileShapes shapesOf(const QString& file, int slide, bool onReference, QStringList& report) {
  int skipped = 0;
  const std::vector<GeoFeature> features = readGeoJson(file.toStdString(), &skipped);
  FileShapes out;
  out.slide = slide;
  out.ignored = skipped;
  for (const GeoFeature& f : features) {
    for (const auto& ring : f.polygons) {
      const auto rect = asRectangle(ring);
      const bool box = rect && (f.classification.empty() || isRoiClass(f.classification));
      if (box && onReference) {
        out.boxes.push_back({f.name.empty() ? f.classification : f.name, *rect});
      } else if (isRoiClass(f.classification) || box) {
        ++out.ignored;  // an ROI outline on another slide (as the export writes them): not a lumen
      } else {
        out.outlines.emplace_back(f.name, ring);
      }
    }
  }
  if (skipped > 0) report << Text::tr("  %n shape(s) that are not polygons were skipped", nullptr, skipped);
  return out;
}

// The ROI whose box holds the outline's centre once mapped into the reference frame, -1 when none.
int roiOf(const StackRegistration& reg, size_t k, const std::vector<cv::Point2d>& ring) {
  const cv::Point2d c = polygonCentroid(ring);
  for (size_t r = 0; r < reg.rois.size(); ++r)
    if (cv::Rect2d(reg.rois[r].box0).contains(apply(reg.finalToRef[r][k], c))) return int(r);
  return -1;
}

std::vector<LumenEntry> lumenFrom(const StackRegistration& reg, const std::vector<FileShapes>& shapes,
                                  QStringList& report, Progress& progress) {
  std::vector<LumenEntry> out;
  for (size_t r = 0; r < reg.rois.size(); ++r) {
    LumenEntry e;
    e.origin = MaskOrigin::Imported;
    e.masks = emptyMasks(roiFrame(reg, int(r), 0));
    e.notes.assign(reg.files.size(), "no GeoJSON file");
    int outlines = 0;
    for (const FileShapes& s : shapes) {
      const size_t k = size_t(s.slide);
      std::vector<std::vector<cv::Point2d>> mine;
      for (const auto& [feature, ring] : s.outlines)
        if (roiOf(reg, k, ring) == int(r)) mine.push_back(ring);
      e.masks.sections[k] = polygonsToFrameMask(e.masks, mine, reg.finalToRef[r][k]);
      e.notes[k] = std::to_string(mine.size()) + " outline(s) from GeoJSON";
      outlines += int(mine.size());
    }
    if (outlines > 0) out.push_back(std::move(e));
    progress.check();
  }
  for (const FileShapes& s : shapes)
    for (const auto& [feature, ring] : s.outlines)
      if (roiOf(reg, size_t(s.slide), ring) < 0)
        report << Text::tr("  the outline “%1” on %2 lies in no ROI: ignored")
                      .arg(QString::fromStdString(feature), name(reg.files[size_t(s.slide)]));
  return out;
}

}  // namespace

int slideForGeoJson(const QString& file, const std::vector<std::string>& slides) {
  const QString stem = QFileInfo(file).completeBaseName();  // "section-03" or "section-03.tif"
  int best = -1;
  qsizetype bestLength = 0;
  for (size_t i = 0; i < slides.size(); ++i) {
    const QFileInfo slide(QString::fromStdString(slides[i]));
    for (const QString& candidate : {slide.fileName(), slide.completeBaseName()}) {
      const bool prefix =
          stem.startsWith(candidate) && (stem.size() == candidate.size() || !stem[candidate.size()].isLetterOrNumber());
      if (prefix && candidate.size() > bestLength) best = int(i), bestLength = candidate.size();
    }
  }
  return best;
}

GeoImportOutcome importGeoJson(const GeoImportRequest& request, Progress& progress) {
  GeoImportOutcome out;
  out.registration = request.registration;
  const std::vector<std::string>& slides = request.registration ? request.registration->files : request.slides;
  QStringList report;
  std::vector<FileShapes> shapes;
  for (qsizetype i = 0; i < request.files.size(); ++i) {
    const QString& file = request.files[i];
    progress.report(ProgressStage::GeoJson, int(i), int(request.files.size()), file.toStdString());
    const int slide = slideForGeoJson(file, slides);
    if (slide < 0) {
      report << Text::tr("%1: no slide of that name in the stack: skipped").arg(QFileInfo(file).fileName());
      continue;
    }
    const bool onReference = slides[size_t(slide)] == request.referenceSlide;
    QStringList notes;
    FileShapes s = shapesOf(file, slide, onReference, notes);
    report << Text::tr("%1 → section %2 (%3): %n ROI box(es), ", nullptr, int(s.boxes.size()))
                      .arg(QFileInfo(file).fileName())
                      .arg(slide + 1)
                      .arg(name(slides[size_t(slide)])) +
                  Text::tr("%n lumen outline(s)", nullptr, int(s.outlines.size()));
    if (s.ignored > 0)
      report << Text::tr("  %n ROI outline(s) off the reference slide ignored (ROIs are drawn on the reference)",
                         nullptr, s.ignored);
    report << notes;
    out.rois.insert(out.rois.end(), s.boxes.begin(), s.boxes.end());
    shapes.push_back(std::move(s));
  }
  bool anyOutline = false;
  for (const FileShapes& s : shapes) anyOutline = anyOutline || !s.outlines.empty();
  if (anyOutline && !request.registration)
    report << Text::tr("Lumen outlines need a registration: register first, then import them.");
  if (anyOutline && request.registration) out.lumen = lumenFrom(*request.registration, shapes, report, progress);
  out.report = report.join(QLatin1Char('\n'));
  return out;
}

GeoJsonImportJob::GeoJsonImportJob(QObject* parent)
    : QObject(parent), m_job(new CoreJob(QStringLiteral("geojson import"), this)) {
  m_job->setCancelWins(true);
  connect(m_job, &CoreJob::failed, this, [this](const QString& message) {
    auto o = std::make_shared<GeoImportOutcome>();
    o->error = message;
    Q_EMIT finished(o);
  });
  connect(m_job, &CoreJob::cancelled, this, [this] {
    auto o = std::make_shared<GeoImportOutcome>();
    o->cancelled = true;
    Q_EMIT finished(o);
  });
}

GeoJsonImportJob::~GeoJsonImportJob() = default;

bool GeoJsonImportJob::start(GeoImportRequest request) {
  return m_job->start(
      [request = std::move(request)](Progress& p) { return importGeoJson(request, p); },
      [this](GeoImportOutcome o) { Q_EMIT finished(std::make_shared<const GeoImportOutcome>(std::move(o))); });
}

bool GeoJsonImportJob::isRunning() const { return m_job->isRunning(); }
void GeoJsonImportJob::cancel() { m_job->cancel(); }

}  // namespace wsi::ui
