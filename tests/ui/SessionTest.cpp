// The session model in the real main window: one modified flag; a result remembers its inputs and
// is marked stale (Results and the alignment check say so) when they change, current again when the
// change is undone, dropped when another stack is opened; a running registration's inputs cannot
// change without the question (no: refused, yes: cancelled); a result of another stack is never
// attached nor autosaved (the race of a registration finishing after the stack changed); quitting
// while work runs asks; an unreadable slice is excluded with a message.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "core/common/Progress.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/check/AlignmentCheckDock.h"
#include "ui/check/AlignmentCheckView.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/register/RegisterPanel.h"
#include "ui/register/RegistrationWorker.h"
#include "ui/results/ResultsPanel.h"
#include "ui/roi/RoiModel.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

// A result of the session's current inputs, as a finished run would deliver it.
std::shared_ptr<const StackRegistration> resultOf(const Session& s) {
  const RunInputs in = s.currentInputs();
  auto reg = std::make_shared<StackRegistration>();
  reg->files = in.files;
  reg->rois = in.rois;
  reg->reference = in.reference;
  const size_t n = in.files.size();
  reg->sizes0.assign(n, cv::Size(1024, 1024));
  reg->sliceStatus.assign(n, StageStatus::Ok);
  reg->wholeToRef.assign(n, Transform::Identity());
  reg->regionalToRef.assign(in.rois.size(), reg->wholeToRef);
  reg->finalToRef = reg->regionalToRef;
  for (size_t k = 0; k + 1 < n; ++k) {
    PairReport p;
    p.fixed = int(k);
    p.moving = int(k + 1);
    reg->pairs.push_back(p);
  }
  return reg;
}

}  // namespace

class SessionTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void init();
  void cleanup();
  void staleWhenInputsChange();
  void oneModifiedFlag();
  void runningRegistrationGuardsItsInputs();
  void resultOfAnotherStackIsNeverAttached();
  void quitAsksWhileWorkRuns();
  void unreadableSliceIsExcluded();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-session-XXXXXX")};
  QString m_stackA, m_stackB;
  std::unique_ptr<MainWindow> m_window;
  RegistrationDocks* m_docks = nullptr;
  AlignmentCheckDock* m_check = nullptr;
  QStringList m_questions;
  bool m_answer = false;
};

void SessionTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-session-test"));
  QGuiApplication::setQuitOnLastWindowClosed(false);
  m_stackA = m_tmp.filePath(QStringLiteral("a"));
  m_stackB = m_tmp.filePath(QStringLiteral("b"));
  generateStack(synthPreset("tiny"), m_stackA.toStdString(), Progress::none());
  QDir().mkpath(m_stackB);
  for (const QString& f : QDir(m_stackA).entryList({QStringLiteral("*.tif")}))
    QVERIFY(QFile::copy(m_stackA + QLatin1Char('/') + f, m_stackB + QLatin1Char('/') + f));
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void SessionTest::init() {
  QFile::remove(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                QStringLiteral("/autosave.wsiproj"));
  m_window = std::make_unique<MainWindow>();
  m_docks = new RegistrationDocks(*m_window);
  m_check = new AlignmentCheckDock(*m_window);
  m_docks->registerPanel()->setQuiet(true);
  m_questions.clear();
  m_window->session()->setAskStop([this](const QString& q) {
    m_questions << q;
    return m_answer;
  });
  m_window->resize(1300, 850);
  m_window->show();
  QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
  QVERIFY(m_window->openPaths({m_stackA}));
  m_window->setRois({RoiItem{QStringLiteral("v1"), QRect(300, 250, 350, 300), {}}});
}

void SessionTest::cleanup() { m_window.reset(); }

void SessionTest::staleWhenInputsChange() {
  Session& s = *m_window->session();
  QVERIFY(sessiontest::attachResult(*m_window, resultOf(s)));
  QVERIFY(!s.isStale());
  QVERIFY(m_docks->resultsPanel()->staleText().isEmpty());
  // Moving the ROI: stale, and both the Results tab and the alignment check say so.
  s.roiModel()->setBox(0, QRect(320, 250, 350, 300));
  QVERIFY(s.staleReasons() == std::vector<StaleReason>{StaleReason::Rois});
  QVERIFY2(m_docks->resultsPanel()->staleText().contains(QStringLiteral("the ROIs")),
           qPrintable(m_docks->resultsPanel()->staleText()));
  QCOMPARE(m_check->view()->staleText(), s.staleText());
  m_docks->resultsPanel()->parentWidget()->raise();  // the Results tab
  QTest::qWait(200);
  m_window->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/session-results-stale.png"));
  // Undone: the result fits its inputs again.
  s.roiModel()->undo();
  QVERIFY(!s.isStale());
  QVERIFY(m_check->view()->staleText().isEmpty());
  // Parameters, order, reference: each named.
  RegistrationParams p = s.params();
  p.regional.levels = 3;
  QVERIFY(s.setParams(p));
  QVERIFY(s.staleReasons() == std::vector<StaleReason>{StaleReason::Params});
  QVERIFY(s.setParams(RegistrationParams{}));
  QVERIFY(!s.isStale());
  m_window->thumbnailStrip()->moveSlice(3, 2);
  QVERIFY(s.staleReasons() == std::vector<StaleReason>{StaleReason::Slices});
  m_window->thumbnailStrip()->moveSlice(2, 3);
  QVERIFY(!s.isStale());
  QVERIFY(m_window->setReferenceSlice(2));
  QVERIFY(s.staleReasons() == std::vector<StaleReason>{StaleReason::Reference});
  QVERIFY(s.result());  // stale, not dropped
  // Another stack: the result and its masks are gone.
  QVERIFY(m_window->openPaths({m_stackB}));
  QVERIFY(!s.result());
  QVERIFY(!s.isStale());
  QVERIFY(m_docks->resultsPanel()->result() == nullptr);
}

void SessionTest::oneModifiedFlag() {
  Session& s = *m_window->session();
  s.markClean();
  QVERIFY(!m_window->isWindowModified());
  const QList<std::function<void()>> edits = {
      [&] { s.roiModel()->addRoi(QRect(600, 600, 100, 100)); },
      [&] { m_window->thumbnailStrip()->setIncluded(1, false); },
      [&] { QVERIFY(m_window->setReferenceSlice(2)); },
      [&] {
        RegistrationParams p;
        p.fine.enabled = true;
        QVERIFY(s.setParams(p));
      },
      [&] { QVERIFY(sessiontest::attachResult(*m_window, resultOf(s))); },
      [&] { QVERIFY(sessiontest::attachMasks(*m_window, {})); },
  };
  for (int i = 0; i < edits.size(); ++i) {
    s.markClean();
    edits[i]();
    QVERIFY2(s.isModified() && m_window->isWindowModified(), qPrintable(QString::number(i)));
  }
  // What the program does by itself is not a change: the reference slice's size arriving, an
  // ROI list refresh, the same parameters again.
  s.markClean();
  s.roiModel()->setReference(QSize(1024, 1024), 0.5);
  QVERIFY(s.setParams(s.params()));
  QVERIFY(!s.isModified());
}

void SessionTest::runningRegistrationGuardsItsInputs() {
  Session& s = *m_window->session();
  int cancels = 0;
  s.setWorkRunning(Work::Registration, true, [&] { ++cancels; });
  const QStringList order = m_window->thumbnailStrip()->order();
  m_answer = false;  // "keep the registration"
  m_window->thumbnailStrip()->moveSlice(0, 2);
  QCOMPARE(m_questions.size(), 1);
  QCOMPARE(m_window->thumbnailStrip()->order(), order);  // the strip shows the stack again
  QCOMPARE(QString::fromStdString(s.stack()->slice(0).path()), order.front());
  m_window->thumbnailStrip()->setIncluded(1, false);
  QVERIFY(!s.stack()->slice(1).excluded());
  QVERIFY(m_window->thumbnailStrip()->isIncluded(1));
  QVERIFY(!s.roiModel()->addRoi(QRect(600, 600, 100, 100)));
  QCOMPARE(s.roiModel()->count(), 1);
  RegistrationParams p;
  p.fine.enabled = true;
  QVERIFY(!s.setParams(p));
  QVERIFY(!m_window->setReferenceSlice(2));
  QVERIFY(!m_window->openPaths({m_stackB}));
  QCOMPARE(QFileInfo(QString::fromStdString(s.stack()->slice(0).path())).path(), m_stackA);
  QCOMPARE(cancels, 0);
  QCOMPARE(m_questions.size(), 6);
  qInfo().noquote() << "question:" << m_questions.front();
  // "Cancel it": the change is made, the run is cancelled once, no second question while it ends.
  m_answer = true;
  QVERIFY(s.roiModel()->addRoi(QRect(600, 600, 100, 100)));
  QCOMPARE(cancels, 1);
  QVERIFY(s.setParams(p));
  QCOMPARE(m_questions.size(), 7);
  QCOMPARE(cancels, 1);
  s.setWorkRunning(Work::Registration, false);
}

// The race of the issue: a registration of stack A finishes after stack B was opened. Opening B
// asks and cancels the run (its result is never delivered), and a result of A arriving anyway is
// dropped: not attached to B, not autosaved.
void SessionTest::resultOfAnotherStackIsNeverAttached() {
  Session& s = *m_window->session();
  const QString autosave =
      QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave.wsiproj");
  const auto resultOfA = resultOf(s);
  RegisterPanel* panel = m_docks->registerPanel();
  QSignalSpy ready(panel, &RegisterPanel::resultReady);
  QSignalSpy cancelled(panel->worker(), &RegistrationWorker::cancelled);
  panel->runButton()->click();
  QVERIFY(panel->worker()->isRunning());
  QVERIFY(s.isRunning(Work::Registration));
  m_answer = true;
  QVERIFY(m_window->openPaths({m_stackB}));  // asks, cancels
  QCOMPARE(m_questions.size(), 1);
  QVERIFY(cancelled.wait(60000));
  QCOMPARE(ready.count(), 0);
  QVERIFY(!s.isRunning(Work::Registration));
  QVERIFY(!s.result());
  QVERIFY(!QFile::exists(autosave));
  // The same result delivered late (as the old code could): dropped with a message.
  Q_EMIT panel->resultReady(resultOfA, {});
  QVERIFY(!s.result());
  QVERIFY(!QFile::exists(autosave));
  QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("another stack")),
           qPrintable(m_window->statusBar()->currentMessage()));
  // A result of B is attached and autosaved.
  m_window->setRois({RoiItem{QStringLiteral("v1"), QRect(300, 250, 350, 300), {}}});
  Q_EMIT panel->resultReady(resultOf(s), {});
  QVERIFY(s.result());
  QVERIFY(QFile::exists(autosave));
}

void SessionTest::quitAsksWhileWorkRuns() {
  Session& s = *m_window->session();
  int cancels = 0;
  s.setWorkRunning(Work::Segmentation, true, [&] { ++cancels; });
  s.markClean();
  m_answer = false;
  QVERIFY(!m_window->close());
  QCOMPARE(m_questions.size(), 1);
  QVERIFY2(m_questions.front().contains(QStringLiteral("lumen segmentation")), qPrintable(m_questions.front()));
  QVERIFY(m_window->isVisible());
  m_answer = true;
  QVERIFY(m_window->close());
  QCOMPARE(cancels, 1);
  s.setWorkRunning(Work::Segmentation, false);
}

void SessionTest::unreadableSliceIsExcluded() {
  const QString broken = m_tmp.filePath(QStringLiteral("broken"));
  QDir().mkpath(broken);
  for (const QString& f : QDir(m_stackA).entryList({QStringLiteral("*.tif")}))
    QVERIFY(QFile::copy(m_stackA + QLatin1Char('/') + f, broken + QLatin1Char('/') + f));
  QFile first(broken + QStringLiteral("/section-01.tif"));
  QVERIFY(first.open(QIODevice::WriteOnly | QIODevice::Truncate));
  first.write("this is not a TIFF");
  first.close();
  QVERIFY(m_window->openPaths({broken}));
  Session& s = *m_window->session();
  QTRY_VERIFY_WITH_TIMEOUT(s.stack()->slice(0).excluded(), 20000);
  QCOMPARE(s.referenceSlice(), 1);  // the first readable slice is the reference
  QVERIFY(!m_window->thumbnailStrip()->isIncluded(0));
  QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("section-01.tif")),
           qPrintable(m_window->statusBar()->currentMessage()));
  QVERIFY(!s.isModified());  // the program's doing, not the user's
  QTest::qWait(300);
  m_window->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/session-unreadable-excluded.png"));
}

QTEST_MAIN(SessionTest)
#include "SessionTest.moc"
