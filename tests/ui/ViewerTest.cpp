// Viewer conventions of QuPath, ASAP and Fiji in the slide view, on a generated stack at 0.5 µm/px:
// a scale bar of a round length in µm that follows the zoom, the cursor position in µm in the
// status bar, the overview navigator (shown when zoomed in, the visible part framed, a click moves
// the view) and the magnification presets 5×, 10×, 20×, 40× from the slide's µm per pixel.
#include <QLabel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "core/common/Progress.h"
#include "core/synth/StackGenerator.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/view/Magnification.h"
#include "ui/view/OverviewNavigator.h"
#include "ui/view/ScaleBar.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

class ViewerTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void scaleBarHasRoundLengths();
  void viewerInTheWindow();

 private:
  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-viewer-XXXXXX")};
  QString m_stack;
};

void ViewerTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
  m_stack = m_tmp.filePath(QStringLiteral("tiny"));
  generateStack(synthPreset("tiny"), m_stack.toStdString(), Progress::none());
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
}

void ViewerTest::scaleBarHasRoundLengths() {
  // 0.5 µm/px at 1:1: 100 px target → 1.5 × 100 × 0.5 = 75 µm → 50 µm = 100 screen px.
  ScaleBar b = scaleBarFor(1.0, 0.5);
  QCOMPARE(b.length, 50.0);
  QCOMPARE(b.screenPx, 100.0);
  QCOMPARE(b.label, QStringLiteral("50 µm"));
  for (double scale : {0.013, 0.07, 0.3, 1.7}) {
    b = scaleBarFor(scale, 0.25);
    QVERIFY2(b.screenPx >= 60 && b.screenPx <= 150, qPrintable(QString::number(b.screenPx)));
    const double mantissa = b.length / std::pow(10.0, std::floor(std::log10(b.length)));
    QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9,
             qPrintable(b.label));
  }
  QCOMPARE(scaleBarFor(0.01, 0.5).label, QStringLiteral("5 mm"));
  QCOMPARE(scaleBarFor(0.5, 0).label, QStringLiteral("200 px"));  // µm/px unknown
  QCOMPARE(magnificationText(40), QStringLiteral("40×"));
  QCOMPARE(magnificationText(2.5), QStringLiteral("2.5×"));
  QCOMPARE(magnificationText(2.0), QStringLiteral("2×"));
  QCOMPARE(magnificationAt(1.0, 0.25), 40.0);
  QCOMPARE(scaleForMagnification(10, 0.5), 0.5);
}

void ViewerTest::viewerInTheWindow() {
  MainWindow w;
  w.resize(1200, 800);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(w.openPaths({m_stack}));
  SlideView* view = w.slideView();
  QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->pendingTiles() == 0, 20000);
  QVERIFY(view->slide()->mppX());
  const double mpp = *view->slide()->mppX();
  // Fitted: the whole slide is in view, no navigator needed.
  QVERIFY(view->navigator()->isHidden());
  QVERIFY(view->scaleBar().screenPx > 0);
  // The magnification presets: 10× = 10 µm per screen px ÷ 10 → scale mpp.
  QCOMPARE(w.actions()->magnifications.size(), 4);
  QCOMPARE(w.actions()->magnifications[1]->text(), QStringLiteral("10×"));
  QCOMPARE(w.actions()->magnifications[1]->shortcut(), QKeySequence(QStringLiteral("Ctrl+2")));
  w.actions()->magnifications[1]->trigger();
  QVERIFY2(std::abs(view->scale() - 10 * mpp / 10) < 1e-9, qPrintable(QString::number(view->scale())));
  QVERIFY2(w.statusBar()->findChild<QLabel*>(QStringLiteral("zoomLevel"))->text().contains(QStringLiteral("(10×)")),
           qPrintable(w.statusBar()->findChild<QLabel*>(QStringLiteral("zoomLevel"))->text()));
  w.actions()->magnifications[3]->trigger();  // 40× on a 0.5 µm/px scan is 2 screen px per level-0 px
  QCOMPARE(view->scale(), std::min(view->maxScale(), 40 * mpp / 10));
  w.actions()->magnifications[2]->trigger();  // 20×
  QCOMPARE(view->scale(), 20 * mpp / 10);
  // The scale bar follows: at 20× (scale 1 for 0.5 µm/px) a round length in µm.
  QCOMPARE(view->scaleBar().label, scaleBarFor(view->scale(), mpp).label);
  QVERIFY(view->scaleBar().label.endsWith(QStringLiteral("µm")));
  // Zoomed in: the navigator shows the whole slide with the visible part framed.
  QTRY_VERIFY_WITH_TIMEOUT(view->navigator()->isVisible() && view->navigator()->hasThumbnail(), 10000);
  const QRectF frame = view->navigator()->viewportFrame();
  QVERIFY(frame.width() < view->navigator()->width() && frame.width() > 10);
  // A click in the navigator's lower-right quarter moves the view there.
  const QPointF before = view->center0();
  const QPoint target(view->navigator()->width() * 3 / 4, view->navigator()->height() * 3 / 4);
  QTest::mouseClick(view->navigator(), Qt::LeftButton, Qt::NoModifier, target);
  QVERIFY(view->center0().x() > before.x() + 100 && view->center0().y() > before.y() + 100);
  // The cursor position in µm.
  QTest::mouseMove(view, QPoint(view->width() / 2, view->height() / 2));
  const QPointF p0 = view->widgetToLevel0(QPointF(view->width() / 2, view->height() / 2));
  auto* position = w.statusBar()->findChild<QLabel*>(QStringLiteral("cursorPosition"));
  QTRY_VERIFY(!position->text().isEmpty());
  QVERIFY2(position->text().contains(QLocale().toString(p0.x() * mpp, 'f', 1) + QStringLiteral(", ")) &&
               position->text().contains(QStringLiteral(" µm")),
           qPrintable(position->text()));
  QTRY_VERIFY_WITH_TIMEOUT(view->pendingTiles() == 0, 20000);
  QTest::qWait(100);
  QVERIFY(w.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/viewer-scale-bar-navigator.png")));
  // View ▸ Overview and View ▸ Scale Bar turn them off.
  w.actions()->overview->trigger();
  QVERIFY(view->navigator()->isHidden());
  w.actions()->scaleBar->trigger();
  QVERIFY(!view->scaleBarVisible());
}

QTEST_MAIN(ViewerTest)
#include "ViewerTest.moc"
