// Project files in the main window: save after ordering/excluding slices, placing ROIs, changing
// parameters and receiving a registration; reopen in a fresh window and compare everything; the
// modified flag and the title's `*`; Save / Discard / Cancel on close; malformed, truncated and
// moved projects leave the open session as it was. Screenshots go to WSI_SCREENSHOT_DIR.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>
#include <memory>

#include "core/common/Progress.h"
#include "core/io/Stack.h"
#include "core/project/Project.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/ProjectTestSupport.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/project/ProjectController.h"
#include "ui/register/RegisterPanel.h"
#include "ui/results/ResultsPanel.h"
#include "ui/roi/RoiModel.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

using namespace wsi::ui::projecttest;

class ProjectTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void savesAndReopensEverything();
  void keepsTheChosenReference();
  void modifiedFollowsEditsAndSave();
  void closeAsksWhenModified();
  void openGuardAsksBeforeReplacingTheStack();
  void malformedProjectLeavesSessionAlone();
  void movedProjectWithSlidesReopens();
  void missingSlidesAreListed();
  void fileMenuHasTheProjectEntries();

 private:
  void waitForTiles(App& s);
  void shot(App& s, const QString& name);

  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-project-XXXXXX")};
  QString m_stackDir;
  QString m_projectPath;
  std::unique_ptr<App> m_saved;     // the session that was saved
  std::unique_ptr<App> m_reopened;  // a fresh window with the project opened
};

void ProjectTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-project-test"));
  QSettings().clear();
  QGuiApplication::setQuitOnLastWindowClosed(false);  // the close tests must not end the test
  QVERIFY(m_tmp.isValid());
  m_stackDir = m_tmp.filePath(QStringLiteral("tiny"));
  QCOMPARE(generateStack(synthPreset("tiny"), m_stackDir.toStdString(), Progress::none()).sections, 4);
  m_projectPath = m_tmp.filePath(QStringLiteral("projects/case 1.wsiproj"));
  QDir().mkpath(QFileInfo(m_projectPath).absolutePath());
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void ProjectTest::waitForTiles(App& s) {
  auto showsCurrent = [&] {
    const int i = s.window.currentSlice();
    return i >= 0 && s.window.slideView()->slide() &&
           s.window.slideView()->slide() == s.window.stack()->slice(size_t(i)).source();
  };
  QTRY_VERIFY_WITH_TIMEOUT(showsCurrent() && s.window.slideView()->pendingTiles() == 0, 20000);
  QTRY_COMPARE_WITH_TIMEOUT(s.window.thumbnailStrip()->thumbnailsLoaded(), int(s.window.stack()->size()), 20000);
  QCoreApplication::processEvents();
}

void ProjectTest::shot(App& s, const QString& name) {
  const QString path = QStringLiteral(WSI_SCREENSHOT_DIR "/project-") + name + QStringLiteral(".png");
  QVERIFY2(s.window.grab().save(path), qPrintable(path));
}

void ProjectTest::savesAndReopensEverything() {
  m_saved = std::make_unique<App>();
  App& s = *m_saved;
  QVERIFY(QTest::qWaitForWindowExposed(&s.window));
  QVERIFY(s.window.openPaths({m_stackDir}));
  QVERIFY(!s.window.isWindowModified());             // a freshly opened stack holds nothing of the user's yet
  s.window.thumbnailStrip()->moveSlice(0, 2);        // 02 03 01 04
  s.window.thumbnailStrip()->setIncluded(3, false);  // 04 excluded
  QVERIFY(s.window.isWindowModified());
  s.window.setRois({RoiItem{QStringLiteral("vessel A"), QRect(300, 250, 350, 300), QColor(QStringLiteral("#1f77b4"))},
                    RoiItem{QStringLiteral("vessel B"), QRect(100, 650, 150, 150), QColor(QStringLiteral("#d62728"))}});
  RegistrationParams params = s.docks->registerPanel()->params();
  params.fine.enabled = !params.fine.enabled;
  params.fine.samples = 5000;
  s.docks->registerPanel()->setParams(params);  // as the Parameters dialog does
  const auto reg = syntheticRegistration(s.window);
  const std::vector<std::vector<double>> dice = {{0.91, 0.88}, {0.95, std::nan("")}};
  QVERIFY(sessiontest::attachResult(s.window, reg, dice));  // as a finished run does
  QCOMPARE(s.window.registration(), reg);
  const QStringList order = s.order();
  waitForTiles(s);

  QVERIFY(s.project->saveAs(m_projectPath));
  QCOMPARE(s.project->projectPath(), QFileInfo(m_projectPath).absoluteFilePath());
  QVERIFY(!s.window.isWindowModified());
  QVERIFY2(s.shownTitle().contains(QStringLiteral("case 1")) && !s.shownTitle().contains(QLatin1Char('*')),
           qPrintable(s.shownTitle()));
  QCOMPARE(QSettings().value(QStringLiteral("recentProjects")).toStringList().value(0), s.project->projectPath());
  QCOMPARE(QSettings().value(QStringLiteral("project/lastDir")).toString(), QFileInfo(m_projectPath).absolutePath());
  // The CLI's reader accepts the file.
  const Project onDisk = loadProject(m_projectPath.toStdString());
  QCOMPARE(int(onDisk.slices.size()), 4);
  QVERIFY(onDisk.result.has_value());

  m_reopened = std::make_unique<App>();
  App& r = *m_reopened;
  QVERIFY(QTest::qWaitForWindowExposed(&r.window));
  QVERIFY2(r.project->openProject(m_projectPath), qPrintable(r.messages.join(QLatin1Char('\n'))));
  QCOMPARE(r.messages, QStringList());
  QCOMPARE(r.order(), order);
  for (size_t i = 0; i < 4; ++i) QCOMPARE(r.window.stack()->slice(i).excluded(), i == 3);
  for (int i = 0; i < 4; ++i) QCOMPARE(r.window.thumbnailStrip()->isIncluded(i), i != 3);
  QCOMPARE(r.window.thumbnailStrip()->order(), order);
  QCOMPARE(r.window.roiModel()->count(), 2);
  for (int i = 0; i < 2; ++i) {
    QCOMPARE(r.window.roiModel()->item(i).name, s.window.roiModel()->item(i).name);
    QCOMPARE(r.window.roiModel()->item(i).box0, s.window.roiModel()->item(i).box0);
    QCOMPARE(r.window.roiModel()->item(i).colour, s.window.roiModel()->item(i).colour);
  }
  QCOMPARE(r.docks->registerPanel()->params().fine.enabled, params.fine.enabled);
  QCOMPARE(Json(r.docks->registerPanel()->params()).dump(), Json(params).dump());
  const auto back = r.window.registration();
  QVERIFY(back);
  QCOMPARE(back->files, reg->files);
  QCOMPARE(back->finalToRef.size(), size_t(2));
  for (size_t roi = 0; roi < 2; ++roi)
    for (size_t i = 0; i < 3; ++i) QVERIFY(back->finalToRef[roi][i].isApprox(reg->finalToRef[roi][i], 1e-12));
  QCOMPARE(r.docks->resultsPanel()->result(), back);
  QCOMPARE(r.docks->resultsPanel()->table()->rowCount(), s.docks->resultsPanel()->table()->rowCount());
  QCOMPARE(r.docks->resultsPanel()->summaryText(), s.docks->resultsPanel()->summaryText());
  QVERIFY2(s.docks->resultsPanel()->summaryText().contains(QStringLiteral("0.8")),
           qPrintable(s.docks->resultsPanel()->summaryText()));  // the Dice mean of ROI 1 is shown
  QVERIFY(!r.window.isWindowModified());
  waitForTiles(r);
  QTRY_VERIFY(!r.window.isWindowModified());  // the reference's size arriving is not an edit
  QVERIFY2(r.shownTitle().contains(QStringLiteral("case 1")), qPrintable(r.shownTitle()));
  QCOMPARE(r.window.referenceSlice(), 0);
  QCOMPARE(r.window.currentSlice(), 0);
  QTRY_VERIFY(std::abs(r.window.slideView()->scale() / r.window.slideView()->fitScale() - 1) < 1e-9);  // fitted
  waitForTiles(r);
  shot(r, QStringLiteral("01-reopened"));
}

// The reference slice chosen in the window is the project's `reference`, and comes back as the
// reference (shown, marked in the strip) when the project is reopened.
void ProjectTest::keepsTheChosenReference() {
  const QString path = m_tmp.filePath(QStringLiteral("projects/reference.wsiproj"));
  {
    App s;
    QVERIFY(s.window.openPaths({m_stackDir}));
    QVERIFY(s.window.setReferenceSlice(2));
    QVERIFY(s.window.isWindowModified());  // a new reference is an edit
    QVERIFY(s.project->saveAs(path));
  }
  QCOMPARE(loadProject(path.toStdString()).reference, 2);
  App r;
  QVERIFY2(r.project->openProject(path), qPrintable(r.messages.join(QLatin1Char('\n'))));
  QCOMPARE(r.window.referenceSlice(), 2);
  QCOMPARE(r.window.thumbnailStrip()->referenceRow(), 2);
  QCOMPARE(r.window.currentSlice(), 2);
  QTRY_VERIFY(!r.window.isWindowModified());
}

void ProjectTest::modifiedFollowsEditsAndSave() {
  App& r = *m_reopened;
  r.window.roiModel()->setBox(0, QRect(310, 250, 350, 300));
  QVERIFY(r.window.isWindowModified());
  QVERIFY2(r.shownTitle().contains(QLatin1Char('*')), qPrintable(r.shownTitle()));
  shot(r, QStringLiteral("02-modified"));
  QVERIFY(r.project->save());  // Ctrl+S: the file it came from
  QVERIFY(!r.window.isWindowModified());
  QVERIFY(!r.shownTitle().contains(QLatin1Char('*')));
  QCOMPARE(loadProject(m_projectPath.toStdString()).rois.at(0).box0, cv::Rect(310, 250, 350, 300));
  // A new result marks it too.
  QVERIFY(sessiontest::attachResult(r.window, syntheticRegistration(r.window)));
  QVERIFY(r.window.isWindowModified());
  QVERIFY(r.project->save());
  QVERIFY(!r.window.isWindowModified());
}

void ProjectTest::closeAsksWhenModified() {
  App& r = *m_reopened;
  r.window.roiModel()->addRoi(QRect(600, 600, 100, 100), QStringLiteral("extra"));
  QVERIFY(r.window.isWindowModified());
  r.asked = 0;
  r.answer = ProjectController::CloseAnswer::Cancel;
  QVERIFY(!r.window.close());
  QCOMPARE(r.asked, 1);
  QVERIFY(r.window.isVisible());
  QCOMPARE(r.window.roiModel()->count(), 3);
  r.answer = ProjectController::CloseAnswer::Discard;
  QVERIFY(r.window.close());
  QCOMPARE(r.asked, 2);
  QVERIFY(!r.window.isVisible());
  QCOMPARE(loadProject(m_projectPath.toStdString()).rois.size(), size_t(2));  // discarded, not saved
  // Unmodified: closes without asking.
  App& s = *m_saved;
  s.asked = 0;
  QVERIFY(!s.window.isWindowModified());
  QVERIFY(s.window.close());
  QCOMPARE(s.asked, 0);
  s.window.show();
}

void ProjectTest::openGuardAsksBeforeReplacingTheStack() {
  App& s = *m_saved;
  s.window.roiModel()->addRoi(QRect(50, 50, 80, 80), QStringLiteral("guarded"));
  s.asked = 0;
  s.answer = ProjectController::CloseAnswer::Cancel;
  s.window.actions()->openFolder->trigger();  // cancelled before any dialog
  QCOMPARE(s.asked, 1);
  QCOMPARE(s.window.roiModel()->count(), 3);
  s.window.roiModel()->undoStack()->undo();
  QCOMPARE(s.window.roiModel()->count(), 2);
}

void ProjectTest::malformedProjectLeavesSessionAlone() {
  App& s = *m_saved;
  const QStringList order = s.order();
  const QByteArray good = readAll(m_projectPath);
  QVERIFY(!good.isEmpty());
  Json j = Json::parse(good.toStdString());
  j["rois"][1]["box"] = {10, 20, -5, 40};
  const QString bad = m_tmp.filePath(QStringLiteral("bad.wsiproj"));
  writeAll(bad, QByteArray::fromStdString(j.dump(2)));
  const QString truncated = m_tmp.filePath(QStringLiteral("truncated.wsiproj"));
  writeAll(truncated, good.left(good.size() / 2));
  const int roisBefore = s.window.roiModel()->count();
  const auto regBefore = s.window.registration();
  s.asked = 0;
  for (const QString& path : {bad, truncated}) {
    s.messages.clear();
    QVERIFY(!s.project->openProject(path));
    QCOMPARE(s.messages.size(), 1);
    QVERIFY2(s.messages.front().contains(path), qPrintable(s.messages.front()));
    if (path == bad)
      QVERIFY2(s.messages.front().contains(QStringLiteral("rois[1].box")), qPrintable(s.messages.front()));
    QCOMPARE(s.order(), order);
    QCOMPARE(s.window.roiModel()->count(), roisBefore);
    QCOMPARE(s.window.registration(), regBefore);
    QCOMPARE(s.project->projectPath(), QFileInfo(m_projectPath).absoluteFilePath());
  }
  QCOMPARE(s.asked, 0);  // nothing asked for a file that cannot be opened
  qInfo().noquote() << "malformed:" << s.project->lastMessage();
}

void ProjectTest::movedProjectWithSlidesReopens() {
  // Saved next to its slides, the project stores relative paths and survives moving the folder.
  App& s = *m_saved;
  const QString inside = m_stackDir + QStringLiteral("/stack.wsiproj");
  QVERIFY(s.project->saveAs(inside));
  QVERIFY(readAll(inside).contains("\"file\": \"section-01.tif\""));
  const QString moved = m_tmp.filePath(QStringLiteral("moved"));
  QVERIFY(QDir().rename(m_stackDir, moved));
  App m;
  QVERIFY(QTest::qWaitForWindowExposed(&m.window));
  QVERIFY2(m.project->openProject(moved + QStringLiteral("/stack.wsiproj")), qPrintable(m.messages.join(u'\n')));
  QCOMPARE(m.window.stack()->size(), size_t(4));
  for (const QString& f : m.order()) QVERIFY2(f.startsWith(moved), qPrintable(f));
  QVERIFY(m.window.registration());
  QVERIFY(m.window.registration()->files.front().rfind(moved.toStdString(), 0) == 0);
  QVERIFY(QDir().rename(moved, m_stackDir));
}

void ProjectTest::missingSlidesAreListed() {
  App& s = *m_saved;
  const QStringList order = s.order();
  const QString gone = m_tmp.filePath(QStringLiteral("gone"));
  QVERIFY(QDir().mkpath(gone));
  for (const char* name : {"section-02.tif", "section-03.tif"})
    QVERIFY(QFile::copy(m_stackDir + QLatin1Char('/') + QLatin1String(name),
                        gone + QLatin1Char('/') + QLatin1String(name)));
  Json j = Json::parse(readAll(m_projectPath).toStdString());
  for (auto& slice : j["slices"]) {
    const std::string name =
        QFileInfo(QString::fromStdString(slice["file"].get<std::string>())).fileName().toStdString();
    slice["file"] = (gone + QLatin1Char('/')).toStdString() + name;
  }
  const QString path = m_tmp.filePath(QStringLiteral("moved-slides.wsiproj"));
  writeAll(path, QByteArray::fromStdString(j.dump(2)));
  s.messages.clear();
  QVERIFY(!s.project->openProject(path));
  QCOMPARE(s.messages.size(), 1);
  const QString& text = s.messages.front();
  qInfo().noquote() << "missing:" << text;
  QVERIFY2(text.contains(gone + QStringLiteral("/section-01.tif")) &&
               text.contains(gone + QStringLiteral("/section-04.tif")),
           qPrintable(text));
  QVERIFY2(!text.contains(QStringLiteral("section-02")) && !text.contains(QStringLiteral("section-03")),
           qPrintable(text));
  QCOMPARE(s.order(), order);
}

void ProjectTest::fileMenuHasTheProjectEntries() {
  App& s = *m_saved;
  QCOMPARE(s.project->openAction()->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+O")));
  QCOMPARE(s.project->saveAction()->shortcut(), QKeySequence(QStringLiteral("Ctrl+S")));
  QCOMPARE(s.project->saveAsAction()->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+S")));
  QMenu* file = s.window.actions()->fileMenu;
  const QList<QAction*> entries = file->actions();
  const auto at = [&](QAction* a) { return entries.indexOf(a); };
  QVERIFY(at(s.project->openAction()) > at(s.window.actions()->openFiles));
  QVERIFY(at(s.project->saveAsAction()) > at(s.project->saveAction()));
  QVERIFY(at(s.window.actions()->quit) > at(s.project->saveAsAction()));
  // Recent projects: the files saved above, newest first.
  const QList<QAction*> recent = s.project->recentMenu()->actions();
  QVERIFY(recent.size() >= 2);
  QCOMPARE(recent.front()->text(), QDir::toNativeSeparators(m_stackDir + QStringLiteral("/stack.wsiproj")));
  file->popup(s.window.mapToGlobal(QPoint(0, 0)));
  QVERIFY(QTest::qWaitForWindowExposed(file));
  QVERIFY(file->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/project-03-file-menu.png")));
  file->hide();
}

QTEST_MAIN(ProjectTest)
#include "ProjectTest.moc"
