// The 3D vessel panel with real core/mesh surfaces: masks in -> surfaces built on a worker ->
// shown, before/after from the registration's transforms, export round trip, the undo of a
// registration (unregisteredMasks) moves the lumen back, sections the segmentation flags or finds
// nothing in are listed, and the view survives a floating dock (Qt makes a new GL context).
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <cmath>

#include <vtkPolyData.h>
#include <opencv2/imgproc.hpp>

#include "core/mesh/VesselMesh.h"
#include "core/metrics/GroundTruth.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/main/MainWindow.h"
#include "ui/vessel3d/Vessel3DDocks.h"
#include "ui/vessel3d/VesselDock.h"
#include "ui/vessel3d/VesselMeshJob.h"
#include "ui/vessel3d/VesselView.h"
#include "ui/vessel3d/VtkOpenGLBridge.h"

using namespace wsi;

Q_DECLARE_METATYPE(std::vector<wsi::RegisteredMasks>)
using namespace wsi::ui;

namespace {

constexpr int kSections = 12;

// A lumen (disk, radius 30 mask px) that wanders in x through the sections; mask px = 2 level-0 px.
RegisteredMasks wanderingLumen(const std::string& name, int wobble) {
  RegisteredMasks m;
  m.roiName = name;
  m.box0 = {1000, 2000, 400, 400};
  m.downsample = 2;
  m.mppX = m.mppY = 0.5;
  for (int k = 0; k < kSections; ++k) {
    cv::Mat mask(m.maskSize(), CV_8UC1, cv::Scalar(0));
    cv::circle(mask, {100 + (k % 2 ? wobble : -wobble), 100}, 30, cv::Scalar(255), cv::FILLED);
    m.sections.push_back(mask);
  }
  return m;
}

Transform shiftX(double dx) {
  Transform t = Transform::Identity();
  t(0, 2) = dx;
  return t;
}

double centroidX(const cv::Mat& mask) {
  const cv::Moments mo = cv::moments(mask, true);
  return mo.m10 / mo.m00;
}

void save(const QImage& image, const QString& name) {
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  image.save(QStringLiteral(WSI_SCREENSHOT_DIR "/") + name + QStringLiteral(".png"));
}

}  // namespace

class Vessel3DDockTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void unregisteredMasksUndoTheTransform() {
    RegisteredMasks m = wanderingLumen("v", 0);
    std::vector<Transform> toRef(kSections, Transform::Identity());
    toRef[3] = shiftX(20);  // slice 3 -> reference moves +20 level-0 px = +10 mask px
    const RegisteredMasks u = unregisteredMasks(m, toRef);
    QCOMPARE(u.sections.size(), m.sections.size());
    QVERIFY(std::abs(centroidX(u.sections[0]) - centroidX(m.sections[0])) < 0.01);
    // U(p) = M(A p), A shifts by +10 px: the lumen appears 10 px further left before registration.
    QVERIFY2(std::abs(centroidX(u.sections[3]) - (centroidX(m.sections[3]) - 10)) < 0.5,
             qPrintable(QString::number(centroidX(u.sections[3]))));
  }

  void buildsShowsAndExports() {
    auto registration = std::make_shared<StackRegistration>();
    registration->rois = {{"vessel A", {1000, 2000, 400, 400}}};
    registration->finalToRef.resize(1);
    for (int k = 0; k < kSections; ++k) registration->finalToRef[0].push_back(shiftX(k % 2 ? 40 : -40));

    VesselDock dock;
    dock.resize(900, 600);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QSignalSpy ready(&dock, &VesselDock::meshesReady);
    dock.setInputs({wanderingLumen("vessel A", 0)}, registration, {{"vessel A", QColor(80, 160, 230)}});
    QVERIFY(ready.wait(60000));
    QVERIFY(dock.meshes());
    QVERIFY2(dock.meshes()->error.empty(), dock.meshes()->error.c_str());
    QCOMPARE(dock.meshes()->registered.size(), size_t(1));
    QCOMPARE(dock.meshes()->unregistered.size(), size_t(1));
    const MeshStats& s = dock.meshes()->registered[0].stats;
    QVERIFY(s.triangles > 100);
    // A straight cylinder: radius 30 mask px = 30 µm, 12 sections × 4 µm.
    const double expected = M_PI * 30 * 30 * kSections * 4;
    QVERIFY2(std::abs(s.volumeUm3 - expected) < 0.15 * expected, qPrintable(QString::number(s.volumeUm3)));
    // Unregistered, the lumen jumps ±20 µm from section to section: the surface is wider in x.
    double rb[6], ub[6];
    dock.meshes()->registered[0].mesh->GetBounds(rb);
    dock.meshes()->unregistered[0].mesh->GetBounds(ub);
    QVERIFY2(ub[1] - ub[0] > rb[1] - rb[0] + 20, qPrintable(QString("%1 vs %2").arg(ub[1] - ub[0]).arg(rb[1] - rb[0])));

    dock.view()->setBeforeAfter(true);
    QTRY_VERIFY(dock.view()->unregisteredView()->isVisible());
    save(dock.view()->grabImage(), QStringLiteral("vessel3d_dock_before_after"));
    save(dock.grab().toImage(), QStringLiteral("vessel3d_dock_widget"));

    const QString dir = QStringLiteral(WSI_TEST_TMP_DIR "/vessel3d_dock");
    QDir().mkpath(dir);
    for (const QString& ext : {QStringLiteral("stl"), QStringLiteral("vtp")}) {
      const QStringList files = dock.exportMeshes(dir + QStringLiteral("/vessel.") + ext);
      QCOMPARE(files.size(), 1);
      const auto back = readMesh(files[0].toStdString());
      QCOMPARE(back->GetNumberOfPolys(), dock.meshes()->registered[0].mesh->GetNumberOfPolys());
    }
  }

  void thicknessRebuilds() {
    VesselDock dock;
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QSignalSpy ready(&dock, &VesselDock::meshesReady);
    dock.setInputs({wanderingLumen("v", 0)}, nullptr);
    QVERIFY(ready.wait(60000));
    const double v4 = dock.meshes()->registered[0].stats.volumeUm3;
    QVERIFY(dock.meshes()->unregistered.empty());  // no registration, no before/after
    dock.setSectionThickness(8);
    QVERIFY(ready.wait(60000));
    const double v8 = dock.meshes()->registered[0].stats.volumeUm3;
    QVERIFY2(std::abs(v8 / v4 - 2) < 0.1, qPrintable(QString::number(v8 / v4)));
  }

  // "Segment lumen" on a generated stack with its true transforms: masks for every ROI come back
  // (for the session) and, fed back in, give one surface per ROI.
  void segmentsThenMeshes() {
    const QString dir = QStringLiteral(WSI_TEST_TMP_DIR "/vessel3d_segment");
    QDir(dir).removeRecursively();
    generateStack(synthPreset("tiny"), dir.toStdString(), Progress::none());
    const GroundTruth truth = readGroundTruth(dir.toStdString());
    auto reg = std::make_shared<StackRegistration>();
    for (const auto& v : truth.vessels) reg->rois.push_back({v.id, v.roi});
    reg->finalToRef.resize(truth.vessels.size());
    for (size_t i = 0; i < truth.sections.size(); ++i) {
      reg->files.push_back(truth.sections[i].file);
      reg->wholeToRef.push_back(truth.trueToRef(int(i), 0));
      for (auto& roi : reg->finalToRef) roi.push_back(truth.trueToRef(int(i), 0));
    }
    VesselDock dock;
    dock.resize(800, 500);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QSignalSpy ready(&dock, &VesselDock::meshesReady);
    dock.setInputs({}, reg);
    QVERIFY(ready.wait(10000));
    QSignalSpy segmented(&dock, &VesselDock::lumenSegmented);
    QSignalSpy finished(&dock, &VesselDock::segmentationFinished);
    connect(&dock, &VesselDock::lumenSegmented, &dock,
            [&](const std::vector<RegisteredMasks>& masks) { dock.setInputs(masks, reg); });
    dock.segmentLumen();
    QVERIFY(dock.isSegmenting());
    QVERIFY(finished.wait(120000));
    QCOMPARE(segmented.size(), 1);
    const auto masks = segmented.at(0).at(0).value<std::vector<RegisteredMasks>>();
    QCOMPARE(masks.size(), truth.vessels.size());
    for (const auto& m : masks) {
      QCOMPARE(m.sections.size(), truth.sections.size());
      QVERIFY(cv::countNonZero(m.sections[0]) > 0);
    }
    QVERIFY(ready.wait(120000));
    QCOMPARE(dock.meshes()->registered.size(), truth.vessels.size());
    for (const auto& m : dock.meshes()->registered) QVERIFY(m.stats.triangles > 50);
    QTest::qWait(100);  // let the layout follow the status text
    save(dock.grab().toImage(), QStringLiteral("vessel3d_dock_segmented"));
    // The button stays, now to segment again; readable figures, no e-notation.
    QVERIFY(dock.segmentButton()->isVisible());
    QCOMPARE(dock.segmentButton()->text(), QStringLiteral("Segment again"));
    QVERIFY2(dock.statusText().contains(QStringLiteral(" µm³")) && !dock.statusText().contains(QStringLiteral("e+")),
             qPrintable(dock.statusText()));
    // Cancel: the segmentation stops, nothing is handed on.
    dock.segmentLumen();
    QVERIFY(dock.cancelButton()->isVisible());
    dock.cancelSegmentation();
    QVERIFY(finished.wait(60000));
    QCOMPARE(segmented.size(), 1);
    QVERIFY2(dock.statusText().contains(QStringLiteral("cancelled")), qPrintable(dock.statusText()));
    QVERIFY(!dock.cancelButton()->isVisible());

    // Section planes: asking for them rebuilds with each section's registered ROI image.
    const QImage without = dock.view()->grabImage();
    dock.view()->setSectionPlanesVisible(true);
    QVERIFY(ready.wait(120000));
    const auto& planes = dock.meshes()->registered[0].planes;
    QCOMPARE(planes.size(), truth.sections.size());
    for (const auto& p : planes) QVERIFY(!p.rgb.empty() && p.rgb.type() == CV_8UC3);
    QVERIFY(planes[1].zUm > planes[0].zUm);
    const QImage with = dock.view()->grabImage();
    save(with, QStringLiteral("vessel3d_section_planes"));
    // The stained tissue (pink: red and blue above green) appears only with the planes.
    const auto pink = [](const QImage& im) {
      long n = 0;
      for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x) {
          const QRgb c = im.pixel(x, y);
          if (qRed(c) > qGreen(c) + 25 && qBlue(c) > qGreen(c) + 10) ++n;
        }
      return static_cast<double>(n) / (im.width() * im.height());
    };
    qInfo("pink pixels: %.2f %% without, %.2f %% with the planes", 100 * pink(without), 100 * pink(with));
    QVERIFY(pink(without) < 0.005);
    QVERIFY(pink(with) > 0.02);
  }

  // A section the segmentation cannot find a lumen in (its ROI lies on glass here) is listed under
  // the mesh figures while its mask is the segmented one, and no longer once the masks change.
  void missingOrFlaggedSectionsAreListed() {
    const QString dir = QStringLiteral(WSI_TEST_TMP_DIR "/vessel3d_flags");
    QDir(dir).removeRecursively();
    generateStack(synthPreset("tiny"), dir.toStdString(), Progress::none());
    const GroundTruth truth = readGroundTruth(dir.toStdString());
    auto reg = std::make_shared<StackRegistration>();
    reg->rois.push_back({truth.vessels[0].id, truth.vessels[0].roi});
    reg->finalToRef.resize(1);
    for (size_t i = 0; i < truth.sections.size(); ++i) {
      Transform t = truth.trueToRef(int(i), 0);
      if (i == 1) t = rigid(0, 5000, 0) * t;  // section 2 far off the slide: the ROI shows glass
      reg->files.push_back(truth.sections[i].file);
      reg->wholeToRef.push_back(t);
      reg->finalToRef[0].push_back(t);
    }
    VesselDock dock;
    dock.resize(800, 500);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QSignalSpy ready(&dock, &VesselDock::meshesReady);
    dock.setInputs({}, reg);
    QVERIFY(ready.wait(10000));
    QSignalSpy finished(&dock, &VesselDock::segmentationFinished);
    std::vector<RegisteredMasks> segmented;
    connect(&dock, &VesselDock::lumenSegmented, &dock, [&](const std::vector<RegisteredMasks>& masks) {
      segmented = masks;
      dock.setInputs(masks, reg);
    });
    dock.segmentLumen();
    QVERIFY(finished.wait(120000));
    QVERIFY(ready.wait(120000));
    const auto statusText = [&dock] {
      QString all;
      for (const QLabel* l : dock.findChildren<QLabel*>()) all += l->text() + QLatin1Char('\n');
      return all;
    };
    const QString name = QString::fromStdString(truth.vessels[0].id);
    QVERIFY2(statusText().contains(name + QStringLiteral(" section 2: no lumen found")), qPrintable(statusText()));
    QVERIFY(!statusText().contains(name + QStringLiteral(" section 1:")));
    // An edited (new) mask for section 2: the note no longer applies.
    segmented[0].sections[1] = segmented[0].sections[0].clone();
    dock.setInputs(segmented, reg);
    QVERIFY(ready.wait(120000));
    QVERIFY2(!statusText().contains(QStringLiteral("section 2:")), qPrintable(statusText()));
  }

  // The wiring: the session's masks (made, imported or edited) reach the 3D view.
  void followsTheMainWindowMasks() {
    MainWindow window;
    auto* docks = new Vessel3DDocks(window);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto reg = std::make_shared<StackRegistration>();  // a result for the masks to belong to
    for (int k = 0; k < kSections; ++k) reg->files.push_back("/nonexistent/s" + std::to_string(k) + ".tif");
    reg->rois = {{"edited", {1000, 2000, 400, 400}}};
    reg->finalToRef = {std::vector<Transform>(kSections, Transform::Identity())};
    QVERIFY(sessiontest::attachResult(window, reg));
    QSignalSpy ready(docks->dock(), &VesselDock::meshesReady);
    QVERIFY(sessiontest::attachMasks(window, {wanderingLumen("edited", 0)}));
    QVERIFY(ready.wait(60000));
    QVERIFY(docks->dock()->meshes());
    QCOMPARE(docks->dock()->meshes()->registered.size(), size_t(1));
    const long before = docks->dock()->meshes()->registered[0].stats.triangles;
    RegisteredMasks edited = wanderingLumen("edited", 0);
    for (auto& m : edited.sections) cv::circle(m, {150, 150}, 20, cv::Scalar(255), cv::FILLED);  // a brush stroke
    window.session()->setEditedMasks({edited});
    QVERIFY(ready.wait(60000));
    QVERIFY(docks->dock()->meshes()->registered[0].stats.triangles != before);
    QVERIFY(sessiontest::attachMasks(window, {}));
    QVERIFY(ready.wait(60000));
    QVERIFY(!docks->dock()->meshes());
    // "Segment lumen" hands its masks to the session for the result they were made for.
    Q_EMIT docks->dock()->lumenSegmented({wanderingLumen("edited", 2)}, reg, {{"a", "b", "c", "d"}});
    QCOMPARE(window.session()->lumen().size(), size_t(1));
    QVERIFY(window.session()->lumen()[0].origin == MaskOrigin::Segmented);
    QCOMPARE(window.session()->lumen()[0].notes.size(), size_t(4));
    QVERIFY(window.session()->isModified());
    const uchar* kept = window.session()->lumen()[0].masks.sections[0].data;
    // Masks segmented for another (an earlier) result are dropped.
    Q_EMIT docks->dock()->lumenSegmented({wanderingLumen("edited", 3)}, std::make_shared<StackRegistration>(*reg), {});
    QCOMPARE(window.session()->lumen()[0].masks.sections[0].data, kept);
  }

  void survivesFloatingDock() {
    QMainWindow window;
    auto* view = new VesselView;
    auto* dockWidget = new QDockWidget(QStringLiteral("3D"));
    dockWidget->setWidget(view);
    window.addDockWidget(Qt::RightDockWidgetArea, dockWidget);
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    view->setSurfaces({{QStringLiteral("v"), QColor(230, 90, 70),
                        buildVesselSurface(wanderingLumen("v", 0), MeshParams{}, Progress::none())}});
    const QImage docked = view->grabImage();
    dockWidget->setFloating(true);  // a new top-level window: Qt recreates the GL context
    QTest::qWait(200);
    QTRY_VERIFY(view->isVisible());
    const QImage floating = view->grabImage();
    save(floating, QStringLiteral("vessel3d_floating"));
    QVERIFY(!floating.isNull());
    // The surface colour is still there after the context change (not a black or empty frame).
    long red = 0;
    for (int y = 0; y < floating.height(); ++y)
      for (int x = 0; x < floating.width(); ++x) {
        const QRgb p = floating.pixel(x, y);
        if (qRed(p) > 120 && qRed(p) > qBlue(p) + 40) ++red;
      }
    QVERIFY2(red > floating.width() * floating.height() / 50, qPrintable(QString::number(red)));
    Q_UNUSED(docked);
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(VtkOpenGLBridge::defaultFormat());
  QApplication app(argc, argv);
  Vessel3DDockTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "Vessel3DDockTest.moc"
