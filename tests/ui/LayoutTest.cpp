// The layout and the details of daily use in the window as app/gui/main.cpp builds it (without the
// GL dock): the side docks keep their width through a result, long file names and every alignment
// mode, and a saved layout with a huge dock is brought back; the first tab is the ROI list; the
// chart's colours are the ROI boxes'; an ROI with no area cannot be drawn; a missing input is a
// hint, not a failure; readable units; the Help menu (About, the user guide with its pictures);
// a missing CJK font is reported with the package to install.
#include <QChart>
#include <QComboBox>
#include <QDockWidget>
#include <QLineSeries>
#include <QMenuBar>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QtTest>
#include <algorithm>

#include "core/common/Progress.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/check/AlignmentCheckDock.h"
#include "ui/check/AlignmentCheckView.h"
#include "ui/common/RecentList.h"
#include "ui/export/ExportActions.h"
#include "ui/help/HelpMenu.h"
#include "ui/lumen/ImportActions.h"
#include "ui/main/Language.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/register/RegisterPanel.h"
#include "ui/results/ResultsPanel.h"
#include "ui/roi/RoiModel.h"
#include "ui/vessel3d/MeshSummary.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

struct App {
  MainWindow window;
  RegistrationDocks* docks = new RegistrationDocks(window);
  AlignmentCheckDock* check = new AlignmentCheckDock(window);
  App() {
    new ExportActions(window);
    new ImportActions(window);
    addHelpMenu(window);
    docks->registerPanel()->setQuiet(true);
    window.resize(1300, 850);
    window.show();
  }
  // The width of the side docks as seen (a tab behind another keeps a stale size).
  int rightWidth() const {
    int w = 0;
    for (QDockWidget* d : window.findChildren<QDockWidget*>())
      if (window.dockWidgetArea(d) == Qt::RightDockWidgetArea && !d->visibleRegion().isEmpty())
        w = std::max(w, d->width());
    return w;
  }
};

}  // namespace

class LayoutTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void docksKeepTheirWidth();
  void savedHugeDockIsBroughtBack();
  void recentListKeepsTheNewestFirst();
  void roiColoursAreTheSameInTheChart();
  void noRoiWithoutArea();
  void readableUnitsAndHints();
  void helpMenu();
  void missingCjkFontIsReported();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-layout-XXXXXX")};
  QString m_stack;
};

void LayoutTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-layout-test"));
  QSettings().clear();
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));  // digit grouping in the checks
  // Long slide names: the labels that show them must not widen the docks.
  m_stack = m_tmp.filePath(QStringLiteral("case-2026-0042_kidney_CD31_serial-sections_long-name"));
  generateStack(synthPreset("tiny"), m_stack.toStdString(), Progress::none());
  for (const QString& f : QDir(m_stack).entryList({QStringLiteral("section-*.tif")}))
    QFile::rename(m_stack + QLatin1Char('/') + f,
                  m_stack + QStringLiteral("/patient-0042_block-A3_CD31-immunostain_scan-2026-12-17_") + f);
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void LayoutTest::docksKeepTheirWidth() {
  App app;
  QVERIFY(QTest::qWaitForWindowExposed(&app.window));
  QVERIFY(app.window.openPaths({m_stack}));
  app.window.setRois({RoiItem{QStringLiteral("artery with a long descriptive name"), QRect(300, 250, 350, 300), {}}});
  QTest::qWait(100);
  // The first tab shown is the ROI list (not an empty alignment check).
  QDockWidget* roiDock = app.window.findChild<QDockWidget*>(QStringLiteral("roiDock"));
  QVERIFY(roiDock && !roiDock->visibleRegion().isEmpty());
  const int before = app.rightWidth();
  QVERIFY2(before < 0.45 * app.window.width(), qPrintable(QString::number(before)));
  QVERIFY(sessiontest::attachResult(app.window, std::make_shared<StackRegistration>([&] {
                                      StackRegistration reg;
                                      const RunInputs in = app.window.session()->currentInputs();
                                      reg.files = in.files;
                                      reg.rois = in.rois;
                                      reg.sizes0.assign(in.files.size(), cv::Size(1024, 1024));
                                      reg.sliceStatus.assign(in.files.size(), StageStatus::Ok);
                                      reg.wholeToRef.assign(in.files.size(), Transform::Identity());
                                      reg.regionalToRef.assign(1, reg.wholeToRef);
                                      reg.finalToRef = reg.regionalToRef;
                                      for (int k = 0; k + 1 < int(in.files.size()); ++k) {
                                        PairReport p;
                                        p.fixed = k;
                                        p.moving = k + 1;
                                        p.message =
                                            "a long message of the engine about what it did with this pair and why";
                                        p.regional.resize(1);
                                        reg.pairs.push_back(p);
                                      }
                                      return reg;
                                    }())));
  app.check->dock()->raise();
  AlignmentCheckView& view = *app.check->view();
  for (CheckMode m : {CheckMode::Blend, CheckMode::Checkerboard, CheckMode::Difference, CheckMode::SideBySide}) {
    view.setMode(m);
    view.setSection(2);
    QTest::qWait(50);
    QCOMPARE(app.rightWidth(), before);
  }
  app.docks->resultsPanel()->parentWidget()->raise();
  QTest::qWait(50);
  QCOMPARE(app.rightWidth(), before);
  QVERIFY(app.window.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/layout-after-result.png")));
}

void LayoutTest::savedHugeDockIsBroughtBack() {
  {
    App app;
    QVERIFY(QTest::qWaitForWindowExposed(&app.window));
    QList<QDockWidget*> right;
    for (QDockWidget* d : app.window.findChildren<QDockWidget*>())
      if (app.window.dockWidgetArea(d) == Qt::RightDockWidgetArea) right << d;
    app.window.resizeDocks(right, QList<int>(right.size(), 900), Qt::Horizontal);
    QTest::qWait(50);
    QVERIFY(app.rightWidth() > 0.6 * app.window.width());
    QVERIFY(app.window.close());  // saves the layout
  }
  App again;
  QVERIFY(QTest::qWaitForWindowExposed(&again.window));
  QTRY_VERIFY(again.rightWidth() <= MainWindow::kMaxSideDockShare * again.window.width() + 2);
}

// The list behind both recent menus (ui/common/RecentList): newest first, no duplicates, capped.
void LayoutTest::recentListKeepsTheNewestFirst() {
  const RecentList scratch(QStringLiteral("test/recent"));
  for (int i = 0; i < 10; ++i) scratch.add(QString::number(i));
  QCOMPARE(scratch.add(QStringLiteral("5")), (QStringList{"5", "9", "8", "7", "6", "4", "3", "2"}));
  QCOMPARE(scratch.entries().size(), RecentList::kMaxEntries);
}

void LayoutTest::roiColoursAreTheSameInTheChart() {
  App app;
  QVERIFY(app.window.openPaths({m_stack}));
  app.window.setRois({RoiItem{QStringLiteral("a"), QRect(100, 100, 200, 200), QColor(10, 200, 30)},
                      RoiItem{QStringLiteral("b"), QRect(500, 500, 200, 200), QColor(200, 20, 160)}});
  auto reg = std::make_shared<StackRegistration>();
  const RunInputs in = app.window.session()->currentInputs();
  reg->files = in.files;
  reg->rois = in.rois;
  QVERIFY(sessiontest::attachResult(app.window, reg, {{0.9, 0.91, 0.92}, {0.8, 0.82, 0.81}}));
  const auto series = app.docks->resultsPanel()->chart()->series();
  QCOMPARE(series.size(), 2);
  QCOMPARE(qobject_cast<QLineSeries*>(series[0])->pen().color(), QColor(10, 200, 30));
  QCOMPARE(qobject_cast<QLineSeries*>(series[1])->pen().color(), QColor(200, 20, 160));
}

void LayoutTest::noRoiWithoutArea() {
  App app;
  QVERIFY(app.window.openPaths({m_stack}));
  QTRY_VERIFY(!app.window.roiModel()->bounds().isEmpty());
  RoiModel& rois = *app.window.roiModel();
  QVERIFY(!rois.addRoi(QRect(2000, 2000, 300, 300)));  // outside the 1024² slide: no area left
  QVERIFY2(app.window.statusBar()->currentMessage().contains(QStringLiteral("area")),
           qPrintable(app.window.statusBar()->currentMessage()));
  QVERIFY(!rois.addRoi(QRect(10, 10, 8, 40)));
  QVERIFY(app.window.statusBar()->currentMessage().contains(QStringLiteral("too small")));
  QCOMPARE(rois.count(), 0);
  QVERIFY(!rois.addRoi(QRect(1010, 1010, 100, 100)));  // clamped to the slide: 14 × 14 px left
  QVERIFY(rois.addRoi(QRect(1000, 1000, 100, 100)));   // 24 × 24 px left: an ROI
  QCOMPARE(rois.item(0).box0, QRect(1000, 1000, 24, 24));
}

void LayoutTest::readableUnitsAndHints() {
  QCOMPARE(volumeText(4.679e5, true), QStringLiteral("467,900 µm³"));
  QCOMPARE(volumeText(2.5e10, true), QStringLiteral("25.0 mm³"));
  QCOMPARE(volumeText(2.5e9, true), QStringLiteral("2.500 mm³"));
  QCOMPARE(volumeText(4.679e5, false), QStringLiteral("467,900 px³"));
  QCOMPARE(lengthText(23456.0, true), QStringLiteral("23.46 mm"));
  MeshStats stats;
  stats.volumeUm3 = 1.234567e6;
  stats.lengthUm = 812.4;
  stats.triangles = 5120;
  const QString line = meshSummary(QStringLiteral("v1"), stats, false);  // no µm where µm/px is unknown
  QVERIFY2(line.contains(QStringLiteral("volume 1,234,567 px³, length 812 px")), qPrintable(line));
  QVERIFY2(line.contains(QStringLiteral("µm/px unknown")) && !line.contains(QStringLiteral("µm³")), qPrintable(line));
  QVERIFY2(meshSummary(QStringLiteral("v1"), stats, true).contains(QStringLiteral("1,234,567 µm³, length 812.4 µm")),
           qPrintable(meshSummary(QStringLiteral("v1"), stats, true)));
  // Register without an ROI: a hint (signal failed carries it), the panel does not say "Failed".
  App app;
  QVERIFY(app.window.openPaths({m_stack}));
  QSignalSpy hint(app.docks->registerPanel(), &RegisterPanel::failed);
  app.docks->registerPanel()->run();
  QCOMPARE(hint.count(), 1);
  QVERIFY(hint.at(0).at(0).toString().contains(QStringLiteral("ROI")));
  QVERIFY(app.docks->registerPanel()->progressBar()->format() != QStringLiteral("Failed"));
  // A setting the others make ineffective is said on the panel's state line, and taken back.
  RegistrationParams params = app.docks->registerPanel()->params();
  params.regionalEnabled = false;
  params.stack.skipPairs = true;
  app.docks->registerPanel()->setParams(params);  // as the Parameters dialog does
  QVERIFY2(app.docks->registerPanel()->stateText().contains(QStringLiteral("stack.skipPairs")),
           qPrintable(app.docks->registerPanel()->stateText()));
  for (QDockWidget* d : app.window.findChildren<QDockWidget*>())  // the Register tab in front, as a user sees it
    if (d->widget() && d->widget()->isAncestorOf(app.docks->registerPanel())) d->raise();
  QApplication::processEvents();
  QVERIFY(app.docks->registerPanel()->grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/register-panel-note.png")));
  params.regionalEnabled = true;
  app.docks->registerPanel()->setParams(params);
  QVERIFY2(app.docks->registerPanel()->stateText().isEmpty(), qPrintable(app.docks->registerPanel()->stateText()));
}

void LayoutTest::helpMenu() {
  App app;
  QMenu* help = nullptr;
  for (QAction* a : app.window.menuBar()->actions())
    if (a->text().remove(QLatin1Char('&')) == QStringLiteral("Help")) help = a->menu();
  QVERIFY(help);
  QAction* guide = help->findChild<QAction*>(QStringLiteral("userGuideAction"), Qt::FindDirectChildrenOnly);
  QStringList names;
  for (QAction* a : help->actions()) names << a->text().remove(QLatin1Char('&'));
  QVERIFY2(names.contains(QStringLiteral("About WSIStack")) && names.contains(QStringLiteral("User Guide")),
           qPrintable(names.join(QLatin1Char('|'))));
  Q_UNUSED(guide);
  QVERIFY(aboutText().contains(QStringLiteral(WSI_VERSION)));
  const QString path = userGuidePath();
  QVERIFY2(!path.isEmpty(), "the user guide of the source tree");
  GuideDialog dialog(path);
  dialog.show();
  QVERIFY(QTest::qWaitForWindowExposed(&dialog));
  QVERIFY(dialog.browser()->toPlainText().contains(QStringLiteral("WSIStack user guide")));
  // Its screenshots load (relative to the guide).
  const QVariant image =
      dialog.browser()->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("images/roi-drawn.png")));
  QVERIFY(image.isValid());
  QTest::qWait(100);
  QVERIFY(dialog.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/help-user-guide.png")));
}

void LayoutTest::missingCjkFontIsReported() {
  const QString message = missingFontMessage(QStringLiteral("zh_CN"), {});
  QVERIFY2(message.contains(QStringLiteral("fonts-noto-cjk")), qPrintable(message));
  QVERIFY(missingFontMessage(QStringLiteral("zh_CN"), {QStringLiteral("Noto Sans CJK SC")}).isEmpty());
  QVERIFY(missingFontMessage(QStringLiteral("de"), {}).isEmpty());
}

QTEST_MAIN(LayoutTest)
#include "LayoutTest.moc"
