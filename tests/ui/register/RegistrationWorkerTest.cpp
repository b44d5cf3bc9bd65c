// The registration worker and the Register panel on a tiny generated stack: a run finishes with
// ok pairs and Dice from the ground truth, cancel stops within a second, a bad ROI fails with a
// message naming it; the results panel is filled and saved as a screenshot.
#include <chrono>
#include <cmath>
#include <filesystem>

#include <QChart>
#include <QElapsedTimer>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTimer>
#include <QtTest>

#include <unistd.h>

#include "core/metrics/GroundTruth.h"
#include "core/project/Project.h"
#include "core/synth/StackGenerator.h"
#include "ui/register/RegisterPanel.h"
#include "ui/register/RegistrationWorker.h"
#include "ui/results/ResultsPanel.h"

using namespace wsi;
using namespace wsi::ui;
namespace fs = std::filesystem;

using RegPtr = std::shared_ptr<const StackRegistration>;

class RegistrationWorkerTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void finishesWithOkPairs();
  void cancelStopsWithinASecond();
  void roiOutsideTheImageFails();
  void panelRunsAndFillsTheResults();

 private:
  std::vector<std::string> files() const;
  RoiSpec roi(int k) const { return {m_truth.vessels.at(k).id, m_truth.vessels.at(k).roi}; }
  // The generator's box (drawn on section 1) carried onto slice `slice` by the true rigid motion, for
  // a registration with that slice as the reference: the box then holds the vessel there too.
  RoiSpec roiOn(int k, int slice) const {
    const cv::Rect b = m_truth.vessels.at(k).roi;
    const cv::Point2d c = apply(m_truth.trueToRef(0, slice), cv::Point2d(b.x + b.width / 2.0, b.y + b.height / 2.0));
    return {m_truth.vessels.at(k).id,
            cv::Rect(int(std::lround(c.x - b.width / 2.0)), int(std::lround(c.y - b.height / 2.0)), b.width, b.height)};
  }
  std::string m_dir;
  GroundTruth m_truth;
};

void RegistrationWorkerTest::initTestCase() {
  m_dir = std::string(WSI_TEST_TMP_DIR) + "/worker-" + std::to_string(::getpid());
  fs::remove_all(m_dir);
  generateStack(synthPreset("tiny"), m_dir, Progress::none());
  m_truth = readGroundTruth(m_dir);
  QVERIFY(m_truth.vessels.size() >= 2);
  fs::create_directories(WSI_SCREENSHOT_DIR);
}

void RegistrationWorkerTest::cleanupTestCase() { fs::remove_all(m_dir); }

std::vector<std::string> RegistrationWorkerTest::files() const {
  std::vector<std::string> f;
  for (const auto& s : m_truth.sections) f.push_back(s.file);
  return f;
}

void RegistrationWorkerTest::finishesWithOkPairs() {
  RegistrationWorker worker;
  worker.setGroundTruthDir(QString::fromStdString(m_dir));
  QSignalSpy finished(&worker, &RegistrationWorker::finished);
  QSignalSpy failed(&worker, &RegistrationWorker::failed);
  QSignalSpy progress(&worker, &RegistrationWorker::progress);
  // The GUI thread keeps processing events: the longest gap between 5 ms timer ticks.
  QElapsedTimer clock;
  qint64 last = 0, longest = 0;
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    longest = std::max(longest, clock.elapsed() - last);
    last = clock.elapsed();
  });
  QVERIFY(worker.start(files(), {roi(1)}, RegistrationParams{}));
  clock.start();
  ticker.start(5);
  QVERIFY(worker.isRunning());
  QVERIFY(!worker.start(files(), {roi(1)}, RegistrationParams{}));  // one run at a time
  QVERIFY2(finished.wait(240000), qPrintable(failed.isEmpty() ? QString() : failed.first().first().toString()));
  ticker.stop();
  qInfo("longest GUI-thread gap during the registration: %lld ms (%lld ms run)", static_cast<long long>(longest),
        static_cast<long long>(clock.elapsed()));
  QVERIFY2(longest < 250, qPrintable(QString::number(longest)));  // target 100 ms; loose on a shared machine
  QVERIFY(!worker.isRunning());
  QVERIFY(failed.isEmpty());
  QVERIFY(progress.count() >= 3);
  bool sawSlice = false;
  for (const auto& args : progress) sawSlice = sawSlice || args.at(3).toString().contains(QStringLiteral("slice"));
  QVERIFY(sawSlice);
  const RegPtr reg = finished.first().first().value<RegPtr>();
  QVERIFY(reg);
  QCOMPARE(reg->pairs.size(), size_t(3));
  for (const auto& p : reg->pairs) {
    QVERIFY2(p.whole.status == StageStatus::Ok, toString(p.whole.status));
    QVERIFY2(p.regional.at(0).status == StageStatus::Ok, toString(p.regional.at(0).status));
  }
  // Dice of the consecutive pairs from the ground truth masks, computed on the worker thread.
  QCOMPARE(worker.lastDice().size(), size_t(1));
  QCOMPARE(worker.lastDice()[0].size(), size_t(3));
  for (double d : worker.lastDice()[0]) QVERIFY2(d > 0.8, qPrintable(QString::number(d)));
}

void RegistrationWorkerTest::cancelStopsWithinASecond() {
  RegistrationWorker worker;
  QSignalSpy cancelled(&worker, &RegistrationWorker::cancelled);
  QSignalSpy finished(&worker, &RegistrationWorker::finished);
  QSignalSpy failed(&worker, &RegistrationWorker::failed);
  RegistrationParams params;
  // A longer run, so there is something to cancel: the fine stage at level 0, the paper's counts.
  params.fine.enabled = true;
  params.fine.maxSidePx = 0;
  params.fine.iterations = 2000;
  params.fine.samples = 8000;
  QVERIFY(worker.start(files(), {roi(1)}, params));
  QTest::qWait(200);
  QVERIFY(worker.isRunning());
  QElapsedTimer t;
  t.start();
  worker.cancel();
  QVERIFY(cancelled.wait(5000));
  const qint64 ms = t.elapsed();
  qInfo("cancelled after %lld ms", static_cast<long long>(ms));
  QVERIFY2(ms < 1000, qPrintable(QString::number(ms)));
  QVERIFY(!worker.isRunning());
  QTest::qWait(50);
  QCOMPARE(finished.count(), 0);
  QCOMPARE(failed.count(), 0);
  QCOMPARE(cancelled.count(), 1);
}

void RegistrationWorkerTest::roiOutsideTheImageFails() {
  RegistrationWorker worker;
  QSignalSpy failed(&worker, &RegistrationWorker::failed);
  QSignalSpy finished(&worker, &RegistrationWorker::finished);
  QVERIFY(worker.start(files(), {{"far away", cv::Rect(5000, 5000, 200, 200)}}, RegistrationParams{}));
  QVERIFY(failed.wait(30000));
  const QString msg = failed.first().first().toString();
  QVERIFY2(msg.contains(QStringLiteral("ROI far away")), qPrintable(msg));
  QVERIFY2(msg.contains(QStringLiteral("outside")), qPrintable(msg));
  QCOMPARE(finished.count(), 0);
  // The worker is free again.
  QVERIFY(!worker.isRunning());
}

void RegistrationWorkerTest::panelRunsAndFillsTheResults() {
  RegisterPanel panel;
  panel.setQuiet(true);
  panel.setGroundTruthDir(QString::fromStdString(m_dir));
  ResultsPanel results;
  QObject::connect(&panel, &RegisterPanel::resultReady, &results, &ResultsPanel::setResult);
  QSignalSpy failedSpy(&panel, &RegisterPanel::failed);
  // No input yet: a clear message, nothing runs.
  panel.run();
  QCOMPARE(failedSpy.count(), 1);
  QVERIFY(!panel.worker()->isRunning());
  panel.setInputProvider([this] { return RegistrationInput{files(), {roiOn(1, 1), roiOn(0, 1)}, 1}; });
  QSignalSpy ready(&panel, &RegisterPanel::resultReady);
  panel.resize(420, 120);
  panel.show();
  QTest::mouseClick(panel.runButton(), Qt::LeftButton);
  QVERIFY(panel.worker()->isRunning());
  QVERIFY(!panel.runButton()->isEnabled());
  QVERIFY(panel.cancelButton()->isEnabled());
  // Wait for a "register — slice i of n" report and take a screenshot of the running panel.
  QTRY_VERIFY_WITH_TIMEOUT(panel.progressBar()->format().contains(QStringLiteral("Registering — slice")), 120000);
  QVERIFY(panel.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/register-panel-running.png")));
  QVERIFY(ready.wait(240000));
  QVERIFY(panel.runButton()->isEnabled());
  QVERIFY(!panel.cancelButton()->isEnabled());
  const RegPtr reg = results.result();
  QVERIFY(reg);
  QCOMPARE(reg->reference, 1);
  QCOMPARE(results.table()->rowCount(), int(reg->pairs.size() * 2));
  int lines = 0;
  for (QAbstractSeries* s : results.chart()->series()) lines += qobject_cast<QLineSeries*>(s) ? 1 : 0;
  QCOMPARE(lines, 2);
  // The Dice of a generated stack comes from its true masks, and says so.
  const QString truthDice = QString::fromStdString(roi(1).name) + QStringLiteral(" (generator truth): Dice ");
  QVERIFY2(results.summaryText().contains(truthDice + QStringLiteral("0.")) ||
               results.summaryText().contains(truthDice + QStringLiteral("1.")),
           qPrintable(results.summaryText()));
  results.resize(820, 640);
  results.show();
  QTest::qWait(100);
  QVERIFY(results.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/results-panel.png")));
  QVERIFY(panel.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/register-panel-done.png")));
  qInfo("%s", qPrintable(results.summaryText()));

  // Save the result in a project, reopen it: the results panel shows the same.
  Project project;
  for (const auto& f : files()) project.slices.push_back({f, false});
  project.reference = 1;
  for (const auto& r : reg->rois) project.rois.push_back({r.name, r.box0, "#ff0000"});
  project.setResult(*reg, panel.worker()->lastDice());
  const std::string path = m_dir + "/test.wsiproj";
  saveProject(path, project);
  const Project reopened = loadProject(path);
  QVERIFY(reopened.result.has_value());
  ResultsPanel again;
  again.setResult(reopened.result->registration, reopened.result->dicePerRoi);
  QCOMPARE(again.summaryText(), results.summaryText());
  QCOMPARE(again.table()->rowCount(), results.table()->rowCount());
  for (int row = 0; row < results.table()->rowCount(); ++row)
    for (int col = 0; col < ResultsPanel::ColumnCount; ++col)
      QCOMPARE(again.table()->item(row, col)->text(), results.table()->item(row, col)->text());
}

QTEST_MAIN(RegistrationWorkerTest)
#include "RegistrationWorkerTest.moc"
