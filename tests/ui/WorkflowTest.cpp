// The pathologist's workflow end to end in the real main window: open a generated stack, place an
// ROI around a vessel, press Register, wait for the result without blocking the GUI, read the Dice
// in the results panel, and reopen the autosaved project. Screenshots go to WSI_SCREENSHOT_DIR.
#include <QDir>
#include <QElapsedTimer>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

#include "core/common/Progress.h"
#include "core/metrics/GroundTruth.h"
#include "core/project/Project.h"
#include "core/synth/StackGenerator.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/register/RegisterPanel.h"
#include "ui/results/ResultsPanel.h"
#include "ui/roi/RoiModel.h"

using namespace wsi;
using namespace wsi::ui;

class WorkflowTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void registersAndAutosaves();
};

void WorkflowTest::registersAndAutosaves() {
  QStandardPaths::setTestModeEnabled(true);
  QTemporaryDir tmp(QDir::tempPath() + QStringLiteral("/wsistack-workflow-XXXXXX"));
  QVERIFY(tmp.isValid());
  const QString stackDir = tmp.filePath(QStringLiteral("tiny"));
  generateStack(synthPreset("tiny"), stackDir.toStdString(), Progress::none());
  const GroundTruth truth = readGroundTruth(stackDir.toStdString());
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));

  MainWindow window;
  auto* docks = new RegistrationDocks(window);
  window.resize(1300, 850);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(window.openPaths({stackDir}));
  const cv::Rect box = truth.vessels.at(1).roi;
  window.setRois({RoiItem{QStringLiteral("v2"), QRect(box.x, box.y, box.width, box.height), QColor(Qt::blue)}});
  QCOMPARE(int(window.rois().size()), 1);

  // Register; the event loop keeps running (the longest gap between two timer ticks is measured).
  QSignalSpy ready(docks->registerPanel(), &RegisterPanel::resultReady);
  QElapsedTimer clock, gap;
  qint64 longestGap = 0;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] { longestGap = std::max(longestGap, gap.restart()); });
  tick.start(10);
  gap.start();
  clock.start();
  docks->registerPanel()->runButton()->click();
  QVERIFY(ready.wait(120000));
  tick.stop();
  qInfo() << "registration took" << clock.elapsed() << "ms; longest GUI gap" << longestGap << "ms";
  QVERIFY2(longestGap < 250, "the GUI thread stalled during the registration");
  QTest::qWait(200);
  window.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/workflow-after-register.png"));

  // The results panel lists the 3 pairs and the Dice (ground truth found next to the stack) is high.
  QCOMPARE(docks->resultsPanel()->table()->rowCount(), 3);
  const auto dice = ready.at(0).at(1).value<std::vector<std::vector<double>>>();
  QCOMPARE(int(dice.size()), 1);
  for (double d : dice[0]) QVERIFY2(d > 0.85, qPrintable(QStringLiteral("Dice %1").arg(d)));

  // The autosaved project reopens with the same stack, ROI and transforms.
  QVERIFY(!docks->autosavePath().isEmpty());
  const Project p = loadProject(docks->autosavePath().toStdString());
  QCOMPARE(int(p.slices.size()), 4);
  QCOMPARE(int(p.rois.size()), 1);
  QCOMPARE(p.rois[0].box0, box);
  QVERIFY(p.result.has_value());
  const auto& reg = ready.at(0).at(0).value<std::shared_ptr<const StackRegistration>>();
  for (size_t i = 0; i < 4; ++i)
    QVERIFY(p.result->registration->finalToRef[0][i].isApprox(reg->finalToRef[0][i], 1e-9));
}

QTEST_MAIN(WorkflowTest)
#include "WorkflowTest.moc"
