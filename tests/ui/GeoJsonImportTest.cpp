// QuPath in and out through the GUI: GeoJSON rectangles on the reference slide become ROI boxes;
// polygons drawn on each section's own slide become that ROI's lumen masks (origin imported);
// the Export dialog's GeoJSON entry writes one FeatureCollection per slide; importing what it wrote
// gives the same masks again (the round trip within a mask pixel).
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "core/common/Progress.h"
#include "core/export/GeoJson.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/export/ExportActions.h"
#include "ui/export/ExportDialog.h"
#include "ui/export/ExportWorker.h"
#include "ui/lumen/GeoJsonImport.h"
#include "ui/lumen/ImportActions.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/roi/RoiModel.h"

using namespace wsi;
using namespace wsi::ui;

class GeoJsonImportTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void matchesFilesToSlides();
  void importsRoisThenLumenAndRoundTrips();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-geojson-XXXXXX")};
  GroundTruth m_truth;
  QString m_stack;
};

void GeoJsonImportTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  m_stack = m_tmp.filePath(QStringLiteral("tiny"));
  generateStack(synthPreset("tiny"), m_stack.toStdString(), Progress::none());
  m_truth = readGroundTruth(m_stack.toStdString());
}

void GeoJsonImportTest::matchesFilesToSlides() {
  const std::vector<std::string> slides = {"/d/section-1.tif", "/d/section-10.tif", "/d/other.svs"};
  QCOMPARE(slideForGeoJson(QStringLiteral("/x/section-10.geojson"), slides), 1);
  QCOMPARE(slideForGeoJson(QStringLiteral("/x/section-1.tif.geojson"), slides), 0);
  QCOMPARE(slideForGeoJson(QStringLiteral("/x/section-1 - annotations.geojson"), slides), 0);
  QCOMPARE(slideForGeoJson(QStringLiteral("/x/other.geojson"), slides), 2);
  QCOMPARE(slideForGeoJson(QStringLiteral("/x/section-100.geojson"), slides), -1);
}

void GeoJsonImportTest::importsRoisThenLumenAndRoundTrips() {
  MainWindow w;
  new RegistrationDocks(w);
  auto* exports = new ExportActions(w);
  auto* imports = new ImportActions(w);
  imports->setShowReport([](const QString&) {});
  w.resize(1300, 850);
  w.show();
  QVERIFY(w.openPaths({m_stack}));
  // 1. The ROI boxes, drawn in QuPath on the reference slide (section-01).
  const QString in = m_tmp.filePath(QStringLiteral("qupath"));
  QDir().mkpath(in);
  std::vector<GeoFeature> rects;
  for (const auto& v : m_truth.vessels) {
    const cv::Rect& b = v.roi;
    rects.push_back({v.id,
                     "",
                     {{cv::Point2d(b.x, b.y), cv::Point2d(b.x + b.width, b.y),
                       cv::Point2d(b.x + b.width, b.y + b.height), cv::Point2d(b.x, b.y + b.height)}}});
  }
  writeGeoJson((in + QStringLiteral("/section-01.geojson")).toStdString(), rects);
  QSignalSpy done(imports->geoJsonJob(), &GeoJsonImportJob::finished);
  QVERIFY(imports->importGeoJson({in + QStringLiteral("/section-01.geojson")}));
  QVERIFY(done.wait(30000));
  QCOMPARE(w.roiModel()->count(), int(m_truth.vessels.size()));
  for (int i = 0; i < w.roiModel()->count(); ++i) {
    const cv::Rect& b = m_truth.vessels[size_t(i)].roi;
    QCOMPARE(w.roiModel()->item(i).box0, QRect(b.x, b.y, b.width, b.height));
  }
  QVERIFY2(imports->lastReport().contains(QStringLiteral("section-01.geojson → section 1")),
           qPrintable(imports->lastReport()));
  // 2. A result (the true transforms), then lumen outlines on every slide, each in its own frame.
  auto reg = sessiontest::registrationFromTruth(m_truth);
  reg->rois = w.session()->rois();  // the ROIs just imported (the same boxes)
  QVERIFY(sessiontest::attachResult(w, reg));
  QStringList lumenFiles;
  for (size_t k = 0; k < reg->files.size(); ++k) {
    const cv::Rect& b = reg->rois[0].box0;
    const cv::Point2d c =
        apply(Transform(reg->finalToRef[0][k].inverse()), cv::Point2d(b.x + b.width / 2.0, b.y + b.height / 2.0));
    std::vector<cv::Point2d> ring;
    for (int i = 0; i < 24; ++i)
      ring.emplace_back(c.x + 50 * std::cos(2 * M_PI * i / 24), c.y + 35 * std::sin(2 * M_PI * i / 24));
    const QString file = in + QStringLiteral("/lumen/section-0%1.geojson").arg(k + 1);
    QDir().mkpath(in + QStringLiteral("/lumen"));
    writeGeoJson(file.toStdString(), {{"lumen", "Lumen", {ring}}});
    lumenFiles << file;
  }
  QVERIFY(imports->importGeoJson(lumenFiles));
  QVERIFY(done.wait(30000));
  const Session& s = *w.session();
  QCOMPARE(s.lumen().size(), size_t(1));
  QVERIFY(s.lumen()[0].origin == MaskOrigin::Imported);
  QCOMPARE(s.lumen()[0].masks.roiName, reg->rois[0].name);
  std::vector<cv::Mat> first;
  for (const cv::Mat& m : s.lumen()[0].masks.sections) {
    QVERIFY(std::abs(cv::countNonZero(m) -
                     M_PI * 50 * 35 / (s.lumen()[0].masks.downsample * s.lumen()[0].masks.downsample)) <
            0.05 * cv::countNonZero(m));
    first.push_back(m.clone());
  }
  // 3. Export ▸ QuPath annotations; import what it wrote: the same masks.
  auto dialog = std::make_unique<ExportDialog>(exports->currentInput());
  dialog->choose(QStringLiteral("geojson"));
  const QString out = m_tmp.filePath(QStringLiteral("out"));
  dialog->setFolder(out);
  QSignalSpy exported(dialog.get(), &ExportDialog::exportFinished);
  QVERIFY(dialog->startExport());
  QVERIFY(exported.wait(30000));
  QCOMPARE(exported.at(0).at(0).toStringList().size(), int(reg->files.size()));
  QStringList written;
  for (const QString& f : exported.at(0).at(0).toStringList()) written << f;
  QVERIFY(imports->importGeoJson(written));
  QVERIFY(done.wait(30000));
  QCOMPARE(s.lumen().size(), size_t(1));
  for (size_t k = 0; k < first.size(); ++k) {
    cv::Mat diff;
    cv::bitwise_xor(first[k], s.lumen()[0].masks.sections[k], diff);
    QVERIFY2(cv::countNonZero(diff) <= cv::countNonZero(first[k]) / 50,
             qPrintable(QStringLiteral("section %1: %2 px differ").arg(k).arg(cv::countNonZero(diff))));
  }
  // The exported ROI boxes on the reference slide re-import as the same ROIs (no duplicates).
  QCOMPARE(w.roiModel()->count(), int(m_truth.vessels.size()));
}

QTEST_MAIN(GeoJsonImportTest)
#include "GeoJsonImportTest.moc"
