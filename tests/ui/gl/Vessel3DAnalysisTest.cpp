// The 3D dock's vessel analysis on a generated stack's true masks (through its true transforms):
// and on a branching phantom (core's tube model, tests/core/vessel), with and without µm/px.
// "Analyse" runs on a worker and what the dock shows — the figures, the diameter chart, the centre
// lines in the view — is the core analysis of the same masks; the export writes what core writes;
// Cancel stops a run without a result; new masks make the analysis out of date.
#include <QChart>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLineSeries>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QValueAxis>
#include <cmath>

#include "core/common/Json.h"
#include "core/export/TruthMasks.h"
#include "core/lumen/RoiFrame.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/RegistrationIo.h"
#include "core/synth/StackGenerator.h"
#include "core/vessel/VesselMorphometry.h"
#include "tests/core/vessel/VesselPhantom.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/main/MainWindow.h"
#include "ui/vessel3d/MeshSummary.h"
#include "ui/vessel3d/Vessel3DDocks.h"
#include "ui/vessel3d/VesselAnalysisPanel.h"
#include "ui/vessel3d/VesselDock.h"
#include "ui/vessel3d/VesselFiguresTable.h"
#include "ui/vessel3d/VesselView.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

void save(const QImage& image, const QString& name) {
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  image.save(QStringLiteral(WSI_SCREENSHOT_DIR "/") + name + QStringLiteral(".png"));
}

struct TrueStack {
  std::shared_ptr<StackRegistration> registration;
  std::vector<RegisteredMasks> masks;
};

// The "tiny" stack, registered by its true transforms, and every vessel's true masks in its ROI.
TrueStack trueStack(const QString& dir) {
  QDir(dir).removeRecursively();
  generateStack(synthPreset("tiny"), dir.toStdString(), Progress::none());
  const GroundTruth truth = readGroundTruth(dir.toStdString());
  StackTransforms t;
  auto reg = std::make_shared<StackRegistration>();
  for (const auto& v : truth.vessels) t.rois.push_back({v.id, v.roi});
  t.finalToRef.resize(truth.vessels.size());
  for (size_t i = 0; i < truth.sections.size(); ++i) {
    t.files.push_back(truth.sections[i].file);
    t.wholeToRef.push_back(truth.trueToRef(int(i), 0));
    for (auto& roi : t.finalToRef) roi.push_back(truth.trueToRef(int(i), 0));
  }
  t.regionalToRef = t.finalToRef;
  reg->rois = t.rois;
  reg->files = t.files;
  reg->wholeToRef = t.wholeToRef;
  reg->finalToRef = t.finalToRef;
  TrueStack out{reg, {}};
  for (int r = 0; r < int(t.rois.size()); ++r)
    out.masks.push_back(registeredTruthMasks(truth, t, r, roiFrame(t, r, 0).downsample));
  return out;
}

// core's VesselMorphometry.BranchPoint phantom, µm/px `mpp` (0: unknown).
RegisteredMasks branchingPhantom(double mpp) {
  test::PhantomStack s;
  const std::vector<synth::VesselTube> tubes = test::branchingTubes(s);
  RegisteredMasks m = test::phantomMasks(tubes, s);
  m.roiName = "Y";
  m.mppX = m.mppY = mpp;
  return m;
}

// Analyses `masks` in a dock of its own; returns the figures text (the dock's result in *out).
QString analyseInDock(VesselDock& dock, const RegisteredMasks& masks) {
  QSignalSpy ready(&dock, &VesselDock::meshesReady);
  dock.setInputs({masks}, nullptr);
  if (!ready.wait(120000)) return QStringLiteral("no mesh");
  QSignalSpy finished(dock.analysis(), &VesselAnalysisPanel::analysisFinished);
  dock.analysis()->analyse();
  if (!finished.wait(240000)) return QStringLiteral("no analysis");
  return dock.analysis()->figuresText();
}

}  // namespace

class Vessel3DAnalysisTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { m_stack = trueStack(QStringLiteral(WSI_TEST_TMP_DIR "/vessel3d_analysis")); }

  void showsTheCoreAnalysis() {
    VesselDock dock;
    dock.resize(1000, 800);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QSignalSpy ready(&dock, &VesselDock::meshesReady);
    dock.setInputs(m_stack.masks, m_stack.registration);
    QVERIFY(ready.wait(120000));
    VesselAnalysisPanel* panel = dock.analysis();
    QVERIFY(panel->analyseButton()->isEnabled());
    QVERIFY2(!panel->statusText().contains(QStringLiteral("needs")), qPrintable(panel->statusText()));
    QVERIFY(!panel->exportButton()->isEnabled());  // nothing to export yet
    QSignalSpy finished(panel, &VesselAnalysisPanel::analysisFinished);
    panel->analyse();
    QVERIFY(panel->isRunning());
    QVERIFY(panel->cancelButton()->isVisible());
    QVERIFY(finished.wait(240000));
    QVERIFY2(panel->results(), qPrintable(panel->statusText()));
    const auto& shown = panel->results()->rois;
    QCOMPARE(shown.size(), m_stack.masks.size());

    VesselAnalysisParams params;
    params.sectionThicknessUm = dock.sectionThickness();
    const QString figures = panel->figuresText();
    QVERIFY2(!figures.contains(QStringLiteral("e+")) && !figures.contains(QStringLiteral("e-0")), qPrintable(figures));
    int ok = 0;
    for (size_t i = 0; i < shown.size(); ++i) {
      const VesselAnalysis core = analyseVessel(m_stack.masks[i], params, Progress::none());
      QVERIFY2(shown[i].status == core.status, toString(shown[i].status));
      if (core.status != StageStatus::Ok) continue;
      ++ok;
      QVERIFY(core.units.micrometres);
      QCOMPARE(shown[i].length, core.length);
      QCOMPARE(shown[i].tortuosity, core.tortuosity);
      QCOMPARE(shown[i].branchPoints.size(), core.branchPoints.size());
      QVERIFY(std::isfinite(shown[i].surface) && shown[i].surface > 0);
      // The line shown says the same in readable units.
      QVERIFY2(figures.contains(lengthText(core.length, true)), qPrintable(figures));
      QVERIFY2(figures.contains(lengthText(2 * core.meanRadius, true)), qPrintable(figures));
      QVERIFY2(figures.contains(volumeText(core.volume, true)), qPrintable(figures));
      // …and so does its row of the Figures table.
      const QTableWidget* table = panel->figuresTable();
      QCOMPARE(table->item(int(i), kColRoi)->text(), QString::fromStdString(core.roiName));
      QCOMPARE(table->item(int(i), kColLength)->text(), lengthText(core.length, true));
      QCOMPARE(table->item(int(i), kColDiameter)->text(), lengthText(2 * core.meanRadius, true));
      QCOMPARE(table->item(int(i), kColSmallest)->text(), lengthText(2 * core.minRadius, true));
      QCOMPARE(table->item(int(i), kColVolume)->text(), volumeText(core.volume, true));
      QCOMPARE(table->item(int(i), kColTortuosity)->text(), QLocale().toString(core.tortuosity, 'f', 3));
      QCOMPARE(table->item(int(i), kColBranchPoints)->text(), QString::number(core.branchPoints.size()));
    }
    QVERIFY(ok >= 1);

    // The chart: one diameter line per vessel analysed, its largest value the trunk's widest point.
    const auto series = panel->chart()->series();
    QCOMPARE(int(series.size()), ok);
    auto* line = qobject_cast<QLineSeries*>(series.at(0));
    QVERIFY(line && line->count() > 5);
    double maxDiameter = 0;
    for (const QPointF& p : line->points()) maxDiameter = std::max(maxDiameter, p.y());
    QVERIFY2(std::abs(maxDiameter - 2 * shown[0].maxRadius) < 0.01 * maxDiameter + 1e-6,
             qPrintable(QStringLiteral("%1 vs %2").arg(maxDiameter).arg(2 * shown[0].maxRadius)));
    QVERIFY(dock.view()->hasCentrelines());
    QTest::qWait(200);
    save(dock.grab().toImage(), QStringLiteral("vessel3d_analysis_dock"));
    save(dock.view()->grabImage(), QStringLiteral("vessel3d_analysis_view"));

    // Export: JSON (+ CSVs), CSV, VTP.
    const QString dir = QStringLiteral(WSI_TEST_TMP_DIR "/vessel3d_analysis_export");
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    QCOMPARE(panel->exportAnalysis(dir + QStringLiteral("/a.json")).size(), 3);
    const Json j = readJsonFile((dir + QStringLiteral("/a.json")).toStdString());
    QCOMPARE(j["rois"].size(), shown.size());
    QVERIFY(std::abs(j["rois"][0]["length_um"].get<double>() - shown[0].length) < 0.001);  // written to 0.001
    QCOMPARE(panel->exportAnalysis(dir + QStringLiteral("/b.csv")).size(), 2);
    QVERIFY(QFile(dir + QStringLiteral("/b-centreline.csv")).size() > 100);
    const QStringList vtp = panel->exportAnalysis(dir + QStringLiteral("/c.vtp"));
    QCOMPARE(vtp.size(), ok);
    for (const QString& f : vtp) QVERIFY(QFile(f).size() > 100);

    // New masks: out of date, the centre lines leave the view.
    std::vector<RegisteredMasks> edited = m_stack.masks;
    edited[0].sections[0] = edited[0].sections[0].clone();
    dock.setInputs(edited, m_stack.registration);
    QVERIFY(panel->isOutOfDate());
    QVERIFY(!dock.view()->hasCentrelines());
    QVERIFY(panel->figuresText().startsWith(QStringLiteral("Out of date")));
  }

  void branchPointShown() {
    const RegisteredMasks masks = branchingPhantom(0.5);
    VesselDock dock;
    dock.resize(900, 800);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    const QString figures = analyseInDock(dock, masks);
    QVERIFY2(dock.analysis()->results(), qPrintable(figures));
    const VesselAnalysis& shown = dock.analysis()->results()->rois.at(0);
    const VesselAnalysis core = analyseVessel(masks, VesselAnalysisParams{}, Progress::none());
    QCOMPARE(core.branchPoints.size(), size_t(1));
    QCOMPARE(shown.branchPoints.size(), core.branchPoints.size());
    QVERIFY((shown.branchPoints[0] - core.branchPoints[0]).norm() < 1e-9);
    QVERIFY2(figures.contains(QStringLiteral("1 branch point")), qPrintable(figures));
    QVERIFY2(figures.contains(QStringLiteral(" µm")), qPrintable(figures));
    QVERIFY(dock.view()->hasCentrelines());
    dock.view()->setZScale(0.5);
    QTest::qWait(200);
    save(dock.grab().toImage(), QStringLiteral("vessel3d_analysis_branch"));
  }

  // Without µm/px: the figures and the chart say px.
  void pixelUnits() {
    VesselDock dock;
    dock.resize(900, 700);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    const QString figures = analyseInDock(dock, branchingPhantom(0));
    QVERIFY2(dock.analysis()->results(), qPrintable(figures));
    QVERIFY(!dock.analysis()->results()->rois.at(0).units.micrometres);
    QVERIFY2(figures.contains(QStringLiteral(" px")) && !figures.contains(QStringLiteral("µm ")) &&
                 figures.contains(QStringLiteral("µm/px unknown")),
             qPrintable(figures));
    const auto axes = dock.analysis()->chart()->axes(Qt::Vertical);
    QVERIFY(!axes.isEmpty());
    QCOMPARE(axes.at(0)->titleText(), QStringLiteral("diameter (px)"));
  }

  // In the main window, as the user sees it: the session's masks, Analyse in the 3D dock.
  void inTheMainWindow() {
    const GroundTruth truth = readGroundTruth(WSI_TEST_TMP_DIR "/vessel3d_analysis");
    MainWindow window;
    auto* docks = new Vessel3DDocks(window);
    window.resize(1500, 950);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    for (QWidget* w = docks->dock(); w; w = w->parentWidget())
      if (auto* d = qobject_cast<QDockWidget*>(w)) d->raise();  // the 3D tab in front of the ROI list
    QVERIFY(sessiontest::attachResult(window, sessiontest::registrationFromTruth(truth)));
    QSignalSpy ready(docks->dock(), &VesselDock::meshesReady);
    QVERIFY(sessiontest::attachMasks(window, m_stack.masks, MaskOrigin::Imported));
    QVERIFY(ready.wait(120000));
    QSignalSpy finished(docks->dock()->analysis(), &VesselAnalysisPanel::analysisFinished);
    docks->dock()->analysis()->analyseButton()->click();
    QVERIFY(finished.wait(240000));
    QCOMPARE(docks->dock()->analysis()->results()->rois.size(), truth.vessels.size());
    QTest::qWait(300);
    save(window.grab().toImage(), QStringLiteral("vessel3d_analysis_window"));
    auto* tabs = docks->dock()->analysis()->findChild<QTabWidget*>();
    QVERIFY(tabs);
    tabs->setCurrentIndex(1);  // Figures
    QTest::qWait(100);
    save(window.grab().toImage(), QStringLiteral("vessel3d_analysis_window_figures"));
  }

  // The work itself stops at its first check of a cancelled token: no ROI analysed.
  void cancelledWorkStops() {
    CancelToken token;
    token.cancel();
    Progress progress(nullptr, &token);
    const auto r = analyseVessels(m_stack.masks, VesselAnalysisParams{}, progress);
    QVERIFY(r->cancelled);
    QVERIFY(r->rois.empty());
  }

  void cancelStops() {
    VesselAnalysisPanel panel;
    panel.show();
    QVERIFY(!panel.analyseButton()->isEnabled());  // no masks yet
    QVERIFY(panel.statusText().contains(QStringLiteral("needs lumen masks")));
    panel.setInputs(m_stack.masks, 4, {});
    QSignalSpy finished(&panel, &VesselAnalysisPanel::analysisFinished);
    panel.analyse();
    QVERIFY(panel.isRunning());
    panel.cancel();
    QVERIFY(finished.wait(60000));
    QVERIFY(!panel.isRunning());
    QVERIFY(!panel.results());  // nothing shown from a cancelled run
    QVERIFY2(panel.statusText().contains(QStringLiteral("cancelled")), qPrintable(panel.statusText()));
    QVERIFY(!panel.cancelButton()->isVisible());
    QVERIFY(panel.analyseButton()->isEnabled());
    // and it runs again afterwards
    panel.analyse();
    QVERIFY(finished.wait(240000));
    QVERIFY(panel.results());
  }

 private:
  TrueStack m_stack;
};

QTEST_MAIN(Vessel3DAnalysisTest)
#include "Vessel3DAnalysisTest.moc"
