// The main window on a generated tiny stack: open, tiles arrive, draw an ROI with the mouse at low
// zoom, flip slices and zoom by key, undo/redo, reorder/exclude, command line. Screenshots of each
// step go to the build's tests/ui/screenshots/.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QUrl>
#include <cmath>

#include "core/common/Progress.h"
#include "core/synth/StackGenerator.h"
#include "ui/main/LaunchOptions.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/main/RegistrationDocks.h"
#include "ui/main/ThumbnailStrip.h"
#include "ui/register/RegisterPanel.h"
#include "ui/roi/RoiListWidget.h"
#include "ui/roi/RoiModel.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

class MainWindowTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void opensStackAndLoadsTiles();
  void drawsRoiAtLowZoom();
  void movesAndResizesRoi();
  void flipsSlicesByKey();
  void zoomsByKey();
  void undoRemovesRoi();
  void reordersAndExcludes();
  void choosesTheReferenceSlice();
  void renamesRoiWithUndo();
  void opensFromCommandLineWithRois();
  void opensDroppedFolder();
  void showsUnreadableSlice();
  void opensTwoStacksInTurn();
  void remembersRecentStacksAndGeometry();
  void cleanupTestCase();

 private:
  void waitForTiles();
  void shot(const QString& name);
  void drag(QPointF from, QPointF to);

  QTemporaryDir m_tmp{QDir::tempPath() + QStringLiteral("/wsistack-ui-XXXXXX")};
  QString m_stackDir;
  std::unique_ptr<MainWindow> m_window;
  SlideView* m_view = nullptr;
};

void MainWindowTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);  // QSettings go to a test location
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-test"));
  QVERIFY(m_tmp.isValid());
  m_stackDir = m_tmp.filePath(QStringLiteral("tiny"));
  const auto summary = generateStack(synthPreset("tiny"), m_stackDir.toStdString(), Progress::none());
  QCOMPARE(summary.sections, 4);
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  m_window = std::make_unique<MainWindow>();
  m_window->resize(1200, 800);
  m_window->show();
  QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
  m_window->activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
  m_view = m_window->slideView();
}

void MainWindowTest::cleanupTestCase() { m_window.reset(); }

void MainWindowTest::waitForTiles() {
  // The view shows the current slice (opened off the GUI thread) and has all its visible tiles.
  auto showsCurrent = [this] {
    const int i = m_window->currentSlice();
    return i >= 0 && m_view->slide() && m_view->slide() == m_window->stack()->slice(size_t(i)).source();
  };
  QTRY_VERIFY_WITH_TIMEOUT(showsCurrent() && m_view->pendingTiles() == 0, 20000);
  QCoreApplication::processEvents();  // let the last paint happen
}

void MainWindowTest::shot(const QString& name) {
  const QString path = QStringLiteral(WSI_SCREENSHOT_DIR "/") + name + QStringLiteral(".png");
  QVERIFY2(m_window->grab().save(path), qPrintable(path));
}

void MainWindowTest::drag(QPointF from, QPointF to) {
  const QPoint a = from.toPoint(), b = to.toPoint();
  QTest::mousePress(m_view, Qt::LeftButton, Qt::NoModifier, a);
  for (int i = 1; i <= 8; ++i) QTest::mouseMove(m_view, a + (b - a) * i / 8);
  QTest::mouseRelease(m_view, Qt::LeftButton, Qt::NoModifier, b);
}

void MainWindowTest::opensStackAndLoadsTiles() {
  QVERIFY(m_window->openPaths({m_stackDir}));
  QVERIFY(m_window->stack());
  QCOMPARE(m_window->stack()->size(), size_t(4));
  QCOMPARE(m_window->currentSlice(), 0);
  waitForTiles();
  QVERIFY(m_view->viewportsReady() >= 1);
  QVERIFY(m_view->cache().size() > 0);
  // Fitted: the whole 1024² section inside the view.
  QVERIFY(m_view->scale() * 1024 <= std::min(m_view->width(), m_view->height()) + 1);
  QTRY_COMPARE_WITH_TIMEOUT(m_window->thumbnailStrip()->thumbnailsLoaded(), 4, 20000);
  // The painted view shows tissue (not only the white background / grey canvas).
  const QImage img = m_view->grab().toImage();
  const QColor c = img.pixelColor(img.width() / 2, img.height() / 2);
  QVERIFY2(c != QColor(64, 64, 68), "the slide is not painted");
  shot(QStringLiteral("01-opened"));
}

void MainWindowTest::drawsRoiAtLowZoom() {
  m_view->fitToWindow();
  waitForTiles();
  QTest::keyClick(m_window.get(), Qt::Key_R);
  QVERIFY(m_window->actions()->roiMode->isChecked());
  const QRectF want0(300, 250, 350, 300);
  drag(m_view->level0ToWidget(want0.topLeft()), m_view->level0ToWidget(want0.bottomRight()));
  QCOMPARE(m_window->rois().size(), size_t(1));
  const cv::Rect got = m_window->rois().front().box0;
  // Widget points are integers: one widget px is 1/scale level-0 px.
  const double tol = 1.0 / m_view->scale() + 1.0;
  QVERIFY2(
      std::abs(got.x - want0.x()) <= tol && std::abs(got.y - want0.y()) <= tol &&
          std::abs(got.width - want0.width()) <= tol && std::abs(got.height - want0.height()) <= tol,
      qPrintable(
          QStringLiteral("got %1,%2 %3x%4 (tol %5)").arg(got.x).arg(got.y).arg(got.width).arg(got.height).arg(tol)));
  QCOMPARE(m_window->roiModel()->selected(), 0);
  shot(QStringLiteral("02-roi-drawn"));
}

void MainWindowTest::movesAndResizesRoi() {
  const cv::Rect before = m_window->rois().front().box0;
  const QPointF centre = m_view->level0ToWidget(QPointF(before.x + before.width / 2.0, before.y + before.height / 2.0));
  drag(centre, centre + QPointF(20, 10));
  const cv::Rect moved = m_window->rois().front().box0;
  const double tol = 1.0 / m_view->scale() + 1.0;
  QVERIFY(std::abs(moved.x - (before.x + 20 / m_view->scale())) <= tol);
  QVERIFY(std::abs(moved.y - (before.y + 10 / m_view->scale())) <= tol);
  QCOMPARE(moved.size(), before.size());
  // Bottom-right handle: only width and height change.
  const QPointF br = m_view->level0ToWidget(QPointF(moved.x + moved.width, moved.y + moved.height));
  drag(br, br + QPointF(30, 40));
  const cv::Rect resized = m_window->rois().front().box0;
  QCOMPARE(resized.tl(), moved.tl());
  QVERIFY(std::abs(resized.width - (moved.width + 30 / m_view->scale())) <= tol);
  QVERIFY(std::abs(resized.height - (moved.height + 40 / m_view->scale())) <= tol);
  // Two undo steps bring the drawn box back.
  QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(m_window->rois().front().box0, before);
}

void MainWindowTest::flipsSlicesByKey() {
  QTest::keyClick(m_window.get(), Qt::Key_PageDown);
  QCOMPARE(m_window->currentSlice(), 1);
  QTest::keyClick(m_window.get(), Qt::Key_Right);
  QCOMPARE(m_window->currentSlice(), 2);
  QTRY_VERIFY(m_view->slide() && m_view->slide()->path() == m_window->stack()->slice(2).path());
  waitForTiles();
  shot(QStringLiteral("03-slice-3"));
  QTest::keyClick(m_window.get(), Qt::Key_PageUp);
  QCOMPARE(m_window->currentSlice(), 1);
  QTest::keyClick(m_window.get(), Qt::Key_Left);
  QTest::keyClick(m_window.get(), Qt::Key_Left);  // stays at the first
  QCOMPARE(m_window->currentSlice(), 0);
  QTRY_VERIFY(m_view->slide()->path() == m_window->stack()->slice(0).path());
}

void MainWindowTest::zoomsByKey() {
  const double fit = m_view->scale();
  QTest::keyClick(m_window.get(), Qt::Key_Plus);
  QVERIFY(std::abs(m_view->scale() - fit * 1.25) < 1e-9);
  QTest::keyClick(m_window.get(), Qt::Key_Minus);
  QVERIFY(std::abs(m_view->scale() - fit) < 1e-9);
  QTest::keyClick(m_window.get(), Qt::Key_0);
  QCOMPARE(m_view->scale(), 1.0);
  QCOMPARE(m_view->currentLevel(), 0);
  // 2x magnified: tiles of level 0 drawn enlarged, and the viewport completes.
  QTest::keyClick(m_window.get(), Qt::Key_Plus);
  QTest::keyClick(m_window.get(), Qt::Key_Plus);
  QTest::keyClick(m_window.get(), Qt::Key_Plus);
  QTest::keyClick(m_window.get(), Qt::Key_Plus);
  QCOMPARE(m_view->scale(), m_view->maxScale());
  waitForTiles();
  shot(QStringLiteral("04-zoomed-2x"));
  QTest::keyClick(m_window.get(), Qt::Key_F);
  QCOMPARE(m_view->scale(), m_view->fitScale());
  QVERIFY(m_view->currentLevel() > 0);  // a coarser pyramid level at fit
  waitForTiles();
}

void MainWindowTest::undoRemovesRoi() {
  QCOMPARE(m_window->rois().size(), size_t(1));
  QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(m_window->rois().size(), size_t(0));
  shot(QStringLiteral("05-undone"));
  QTest::keyClick(m_window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(m_window->rois().size(), size_t(1));
  // A second ROI gets another colour; Delete removes the selected one.
  const QPointF a = m_view->level0ToWidget(QPointF(100, 650)), b = m_view->level0ToWidget(QPointF(250, 800));
  drag(a, b);
  QCOMPARE(m_window->rois().size(), size_t(2));
  QVERIFY(m_window->roiModel()->item(0).colour != m_window->roiModel()->item(1).colour);
  shot(QStringLiteral("06-two-rois"));
  QTest::keyClick(m_window.get(), Qt::Key_Delete);
  QCOMPARE(m_window->rois().size(), size_t(1));
}

void MainWindowTest::reordersAndExcludes() {
  const std::string first = m_window->stack()->slice(0).path();
  m_window->thumbnailStrip()->moveSlice(0, 2);
  QCOMPARE(m_window->stack()->slice(2).path(), first);
  QCOMPARE(m_window->thumbnailStrip()->order().at(2).toStdString(), first);
  const std::string newFirst = m_window->stack()->slice(0).path();
  m_window->thumbnailStrip()->setIncluded(0, false);
  QVERIFY(m_window->stack()->slice(0).excluded());
  QCOMPARE(m_window->referenceSlice(), 1);
  QCOMPARE(m_window->stack()->activeIndices().size(), size_t(3));
  shot(QStringLiteral("07-reordered-excluded"));
  m_window->thumbnailStrip()->setIncluded(0, true);
  QCOMPARE(m_window->referenceSlice(), 0);
  QCOMPARE(m_window->stack()->slice(0).path(), newFirst);
}

// Any included slice can be the reference (context menu of the strip, or Ctrl+R on the current
// slice): the strip marks it, Register runs onto it, and an excluded reference falls back to the
// first included slice until it is included again.
void MainWindowTest::choosesTheReferenceSlice() {
  MainWindow& w = *m_window;
  ThumbnailStrip* strip = w.thumbnailStrip();
  QCOMPARE(w.referenceSlice(), 0);
  QCOMPARE(strip->referenceRow(), 0);
  Q_EMIT strip->referenceRequested(2);  // "Use as Reference Slice" on the third thumbnail
  QCOMPARE(w.referenceSlice(), 2);
  QCOMPARE(strip->referenceRow(), 2);
  QVERIFY(strip->item(2)->font().bold());
  QVERIFY(!strip->item(0)->font().bold());
  const std::string refPath = w.stack()->slice(2).path();
  RegistrationInput in = registrationInput(w);
  QCOMPARE(int(in.files.size()), 4);
  QCOMPARE(in.files.at(size_t(in.reference)), refPath);
  QCOMPARE(in.reference, 2);
  QTest::qWait(300);  // the thumbnails' frames
  shot(QStringLiteral("07b-reference-slice"));

  // Excluding slice 0 shifts the reference's position among the included slices, not its slice.
  strip->setIncluded(0, false);
  in = registrationInput(w);
  QCOMPARE(int(in.files.size()), 3);
  QCOMPARE(in.files.at(size_t(in.reference)), refPath);
  strip->setIncluded(0, true);
  // An excluded reference: the first included slice stands in; included again, it is back.
  strip->setIncluded(2, false);
  QCOMPARE(w.referenceSlice(), 0);
  QVERIFY(!w.setReferenceSlice(2));
  strip->setIncluded(2, true);
  QCOMPARE(w.referenceSlice(), 2);
  // Reordering keeps the chosen slice.
  strip->moveSlice(2, 3);
  QCOMPARE(w.referenceSlice(), 3);
  QCOMPARE(w.stack()->slice(3).path(), refPath);
  strip->moveSlice(3, 2);

  w.setCurrentSlice(1);
  w.actions()->useAsReference->trigger();
  QCOMPARE(w.referenceSlice(), 1);
  QCOMPARE(w.actions()->useAsReference->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
  QVERIFY(w.setReferenceSlice(0));
  QCOMPARE(strip->referenceRow(), 0);
}

void MainWindowTest::renamesRoiWithUndo() {
  RoiModel* model = m_window->roiModel();
  QCOMPARE(model->count(), 1);
  const QString before = model->item(0).name;
  model->rename(0, QStringLiteral("vessel A"));
  QCOMPARE(QString::fromStdString(m_window->rois().front().name), QStringLiteral("vessel A"));
  model->rename(0, QStringLiteral("   "));  // rejected
  QCOMPARE(model->item(0).name, QStringLiteral("vessel A"));
  model->undoStack()->undo();
  QCOMPARE(model->item(0).name, before);
  // Exact coordinates typed into the list's box column.
  auto* list = m_window->findChild<RoiListWidget*>();
  QVERIFY(list);
  list->topLevelItem(0)->setText(1, QStringLiteral("x 10, y 20, 300 x 200"));
  QTRY_COMPARE(m_window->rois().front().box0, cv::Rect(10, 20, 300, 200));
  list->topLevelItem(0)->setText(1, QStringLiteral("nonsense"));  // ignored, the old text comes back
  QTRY_COMPARE(list->topLevelItem(0)->text(1), model->boxText(0));
  QCOMPARE(m_window->rois().front().box0, cv::Rect(10, 20, 300, 200));
  model->undoStack()->undo();
}

void MainWindowTest::opensFromCommandLineWithRois() {
  const LaunchOptions options =
      parseLaunchArguments({m_stackDir, QStringLiteral("--roi"), QStringLiteral("400,300,200,150,vessel 1")});
  QVERIFY(m_window->applyLaunchOptions(options));
  QCOMPARE(m_window->stack()->size(), size_t(4));
  QCOMPARE(m_window->rois().size(), size_t(1));
  QCOMPARE(m_window->rois().front().name, std::string("vessel 1"));
  QCOMPARE(m_window->rois().front().box0, cv::Rect(400, 300, 200, 150));
  QCOMPARE(m_window->roiModel()->undoStack()->count(), 0);  // placed, not an undoable edit
  waitForTiles();
  // The box is painted in its colour where the view maps it.
  const QPointF tl = m_view->level0ToWidget(QPointF(400, 300));
  const QPointF br = m_view->level0ToWidget(QPointF(600, 450));
  const QImage img = m_view->grab().toImage();
  const QPoint onEdge(int((tl.x() + br.x()) / 2), int(std::lround(br.y())));
  QColor c;
  for (int dy = -2; dy <= 2 && c != m_window->roiModel()->item(0).colour; ++dy)
    c = img.pixelColor(onEdge + QPoint(0, dy));
  QCOMPARE(c, m_window->roiModel()->item(0).colour);
  shot(QStringLiteral("08-command-line-roi"));
}

void MainWindowTest::opensDroppedFolder() {
  auto* mime = new QMimeData;
  mime->setUrls({QUrl::fromLocalFile(m_stackDir)});
  const QPoint pos = m_window->rect().center();
  QDragEnterEvent enter(pos, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(m_window.get(), &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(pos), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  const auto before = m_window->stack();
  QApplication::sendEvent(m_window.get(), &drop);
  QVERIFY(m_window->stack() != before);  // a new stack object
  QCOMPARE(m_window->stack()->size(), size_t(4));
  QCOMPARE(m_window->rois().size(), size_t(0));  // a new stack starts without ROIs
  waitForTiles();
  delete mime;
}

void MainWindowTest::showsUnreadableSlice() {
  // A file with a slide extension that is not a slide: the stack opens, the slice says why not.
  const QString bad = m_tmp.filePath(QStringLiteral("broken.tif"));
  QFile f(bad);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("not a tiff");
  f.close();
  QVERIFY(m_window->openPaths({bad}));
  QCOMPARE(m_window->stack()->size(), size_t(1));
  QTRY_VERIFY(m_window->statusBar()->currentMessage().contains(QStringLiteral("broken.tif")));
  QVERIFY(!m_view->slide());
  shot(QStringLiteral("09-unreadable-slice"));
  QVERIFY(m_window->openPaths({m_stackDir}));
  waitForTiles();
}

// A second stack (two of the first's sections as files): the first's tiles are dropped when it opens
// (TileCache keyed by slide identity, cleared on a new stack), and its slides have ids of their own.
void MainWindowTest::opensTwoStacksInTurn() {
  QVERIFY(m_window->openPaths({m_stackDir}));
  waitForTiles();
  QVERIFY(m_view->cache().size() > 0);
  const std::uint64_t firstId = m_view->slideId();
  QVERIFY(firstId != 0);
  const QDir dir(m_stackDir);
  const QStringList files = dir.entryList({QStringLiteral("section-*.tif")}, QDir::Files, QDir::Name);
  QVERIFY(files.size() >= 4);
  QVERIFY(m_window->openPaths({dir.filePath(files[2]), dir.filePath(files[3])}));
  QCOMPARE(m_window->stack()->size(), size_t(2));
  QCOMPARE(m_view->cache().size(), size_t(0));  // the first stack's tiles are gone
  waitForTiles();
  QVERIFY(m_view->cache().size() > 0);
  QVERIFY(m_view->slideId() != 0 && m_view->slideId() != firstId);
  QVERIFY(m_window->openPaths({m_stackDir}));  // back to the first stack (recent list below)
  waitForTiles();
  QVERIFY(m_view->slideId() != firstId);  // reopened: new slide objects, new ids
}

void MainWindowTest::remembersRecentStacksAndGeometry() {
  const QStringList recent = QSettings().value(QStringLiteral("recentStacks")).toStringList();
  QVERIFY(!recent.isEmpty());
  QCOMPARE(recent.front(), QFileInfo(m_stackDir).absoluteFilePath());  // the latest first, no duplicates
  QCOMPARE(recent.count(recent.front()), 1);
  QVERIFY(!m_window->actions()->recentMenu->actions().isEmpty());
  m_window->resize(1100, 760);
  QTest::qWait(50);
  m_window->close();
  MainWindow again;
  QCOMPARE(again.size(), QSize(1100, 760));
  QCOMPARE(again.actions()->recentMenu->actions().size(), recent.size());
}

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
