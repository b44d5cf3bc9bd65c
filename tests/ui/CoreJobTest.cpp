// ui/common/CoreJob, the one worker-thread helper: the result arrives on the GUI thread after the
// work ran on another one, progress is forwarded, an exception becomes failed(message), cancel()
// stops a job that checks its Progress, "cancel wins" drops a late result, and destroying the
// owner of a running job joins the thread before returning and delivers nothing.
#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include "core/common/Error.h"
#include "ui/common/CoreJob.h"

using namespace wsi;
using namespace wsi::ui;
using namespace std::chrono_literals;

namespace {

// Checks the token every millisecond until cancelled (throws Cancelled) or `limit` has passed.
int spinUntilCancelled(Progress& p, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  int rounds = 0;
  while (std::chrono::steady_clock::now() < end) {
    p.report(ProgressStage::Register, rounds++, 1000000);
    std::this_thread::sleep_for(1ms);
  }
  return rounds;
}

// Sets the flag when the work's scope is left, also by an exception.
struct ExitFlag {
  std::shared_ptr<std::atomic<bool>> flag;
  ~ExitFlag() { flag->store(true); }
};

}  // namespace

class CoreJobTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void resultArrivesOnTheGuiThread();
  void exceptionBecomesAnErrorMessage();
  void runCaughtSortsTheOutcome();
  void cancelStopsTheWork();
  void cancelWinsDropsALateResult();
  void startFromTheResultHandler();
  void destroyingTheOwnerWhileRunningJoinsTheThread();
};

void CoreJobTest::resultArrivesOnTheGuiThread() {
  CoreJob job(QStringLiteral("test"));
  QSignalSpy finished(&job, &CoreJob::finished);
  QSignalSpy progress(&job, &CoreJob::progress);
  QThread* workThread = nullptr;
  QThread* resultThread = nullptr;
  int value = 0;
  QVERIFY(job.start(
      [](Progress& p) {
        p.report(ProgressStage::Lumen, 1, 2, "item");
        return std::make_pair(QThread::currentThread(), 42);
      },
      [&](std::pair<QThread*, int> r) {
        workThread = r.first;
        value = r.second;
        resultThread = QThread::currentThread();
        QVERIFY(!job.isRunning());  // the thread has ended before the delivery
      }));
  QVERIFY(job.isRunning());
  QVERIFY(!job.start([](Progress&) { return 0; }, [](int) {}));  // one at a time
  QVERIFY(finished.wait(5000));
  QCOMPARE(value, 42);
  QVERIFY(workThread != nullptr);
  QVERIFY(workThread != QCoreApplication::instance()->thread());
  QCOMPARE(resultThread, QCoreApplication::instance()->thread());
  QCOMPARE(finished.count(), 1);
  QCOMPARE(progress.count(), 1);
  QVERIFY(progress.at(0).at(0).value<wsi::ProgressStage>() == wsi::ProgressStage::Lumen);
  QCOMPARE(progress.at(0).at(1).toInt(), 1);
  QCOMPARE(progress.at(0).at(3).toString(), QStringLiteral("item"));
}

void CoreJobTest::exceptionBecomesAnErrorMessage() {
  CoreJob job(QStringLiteral("test"));
  QSignalSpy finished(&job, &CoreJob::finished);
  QSignalSpy failed(&job, &CoreJob::failed);
  QSignalSpy cancelled(&job, &CoreJob::cancelled);
  bool delivered = false;
  QVERIFY(job.start([](Progress&) -> int { throw IoError("/x/slide.svs", "cannot read tile 3"); },
                    [&](int) { delivered = true; }));
  QVERIFY(failed.wait(5000));
  QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("cannot read tile 3")));
  QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("slide.svs")));
  QVERIFY(job.start([](Progress&) -> int { throw 7; }, [&](int) { delivered = true; }));
  QVERIFY(failed.wait(5000));
  QCOMPARE(failed.at(1).at(0).toString(), CoreJob::tr("unknown error"));
  QVERIFY(!delivered);
  QCOMPARE(finished.count(), 0);
  QCOMPARE(cancelled.count(), 0);
}

void CoreJobTest::runCaughtSortsTheOutcome() {
  const CaughtOutcome ok = runCaught([] {});
  QVERIFY(!ok.failed && !ok.cancelled && ok.message.isEmpty());
  const CaughtOutcome c = runCaught([] { throw Cancelled(); });
  QVERIFY(c.cancelled && !c.failed);
  const CaughtOutcome e = runCaught([] { throw std::runtime_error("disk full"); });
  QVERIFY(e.failed && !e.cancelled);
  QCOMPARE(e.message, QStringLiteral("disk full"));
  const CaughtOutcome empty = runCaught([] { throw std::runtime_error(""); });  // still a failure with a text
  QVERIFY(empty.failed && !empty.message.isEmpty());
}

void CoreJobTest::cancelStopsTheWork() {
  CoreJob job(QStringLiteral("test"));
  QSignalSpy cancelled(&job, &CoreJob::cancelled);
  QSignalSpy progress(&job, &CoreJob::progress);
  bool delivered = false;
  QVERIFY(job.start([](Progress& p) { return spinUntilCancelled(p, 20s); }, [&](int) { delivered = true; }));
  QVERIFY(progress.wait(5000));  // it is running
  QElapsedTimer timer;
  timer.start();
  job.cancel();
  QVERIFY(cancelled.wait(5000));
  QVERIFY2(timer.elapsed() < 1000, qPrintable(QStringLiteral("%1 ms").arg(timer.elapsed())));
  QVERIFY(!delivered);
  QVERIFY(!job.isRunning());
  QCOMPARE(cancelled.count(), 1);
}

void CoreJobTest::cancelWinsDropsALateResult() {
  for (const bool wins : {false, true}) {
    CoreJob job(QStringLiteral("test"));
    job.setCancelWins(wins);
    QSignalSpy finished(&job, &CoreJob::finished);
    QSignalSpy cancelled(&job, &CoreJob::cancelled);
    auto started = std::make_shared<std::atomic<bool>>(false);
    // the work ignores the token after it was cancelled and returns normally
    QVERIFY(job.start(
        [started](Progress& p) {
          started->store(true);
          while (!p.cancelled()) std::this_thread::sleep_for(1ms);
          return 1;
        },
        [](int) {}));
    QTRY_VERIFY_WITH_TIMEOUT(started->load(), 5000);
    job.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + cancelled.count() == 1, 5000);
    QCOMPARE(cancelled.count(), wins ? 1 : 0);
  }
}

void CoreJobTest::startFromTheResultHandler() {
  CoreJob job(QStringLiteral("test"));
  QSignalSpy finished(&job, &CoreJob::finished);
  int results = 0;
  std::function<void(int)> again = [&](int r) {
    results += r;
    if (results < 3) QVERIFY(job.start([](Progress&) { return 1; }, again));
  };
  QVERIFY(job.start([](Progress&) { return 1; }, again));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 3, 5000);
  QCOMPARE(results, 3);
  QVERIFY(!job.isRunning());
}

void CoreJobTest::destroyingTheOwnerWhileRunningJoinsTheThread() {
  auto exited = std::make_shared<std::atomic<bool>>(false);
  auto started = std::make_shared<std::atomic<bool>>(false);
  bool delivered = false;
  auto* owner = new QObject;
  auto* job = new CoreJob(QStringLiteral("test"), owner);
  QVERIFY(job->start(
      [exited, started](Progress& p) {
        const ExitFlag guard{exited};
        started->store(true);
        return spinUntilCancelled(p, 20s);
      },
      [&](int) { delivered = true; }));
  QTRY_VERIFY_WITH_TIMEOUT(started->load(), 5000);
  QElapsedTimer timer;
  timer.start();
  delete owner;             // cancels and waits
  QVERIFY(exited->load());  // the work has left before the destructor returned
  QVERIFY(timer.elapsed() < 2000);
  QTest::qWait(50);  // a queued delivery would arrive now
  QCoreApplication::sendPostedEvents();
  QVERIFY(!delivered);
}

QTEST_GUILESS_MAIN(CoreJobTest)
#include "CoreJobTest.moc"
