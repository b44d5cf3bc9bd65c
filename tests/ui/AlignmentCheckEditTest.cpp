// Lumen masks in the alignment check: outlines of the previous section in blue and of the current
// one in green where masks exist, brush strokes with synthetic mouse events that set mask pixels,
// Ctrl+Z in the view that undoes them, and the write-back to MainWindow through the dock.
#include <QDockWidget>
#include <QUndoStack>
#include <QtTest>

#include "tests/ui/AlignmentCheckTestData.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/check/AlignmentCheckDock.h"
#include "ui/check/AlignmentCheckView.h"
#include "ui/check/CheckCanvas.h"
#include "ui/check/MaskEditor.h"
#include "ui/main/MainWindow.h"

using namespace wsi;
using namespace wsi::ui;
using namespace wsi::test;

class AlignmentCheckEditTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void contoursBlueAndGreen();
  void brushStrokeAndUndo();
  void dockWritesMasksBack();

 private:
  std::unique_ptr<CheckData> m_data;
};

static void settle(AlignmentCheckView& view) { QTRY_VERIFY_WITH_TIMEOUT(view.settled(), 30000); }

static void stroke(CheckCanvas* canvas, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}) {
  QTest::mousePress(canvas, Qt::LeftButton, mods, canvas->currentToWidget(from).toPoint());
  for (int i = 1; i <= 8; ++i)
    QTest::mouseMove(canvas, canvas->currentToWidget(from + (to - from) * (i / 8.0)).toPoint());
  QTest::mouseRelease(canvas, Qt::LeftButton, mods, canvas->currentToWidget(to).toPoint());
}

void AlignmentCheckEditTest::initTestCase() { m_data = makeCheckData(); }

void AlignmentCheckEditTest::contoursBlueAndGreen() {
  AlignmentCheckView view;
  view.resize(1000, 760);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setRegistration(m_data->registered);
  view.setSection(2);
  view.setMode(CheckMode::Blend);
  settle(view);
  const QImage without = view.canvas()->grab().toImage();
  QCOMPARE(countColour(without, kPreviousContour), 0);
  QCOMPARE(countColour(without, kCurrentContour), 0);
  // Masks at half the view's resolution: outlines are scaled into the image.
  view.setMasks({truthMasks(*m_data, 2 * view.frame()->downsample)});
  settle(view);
  const QImage with = view.canvas()->grab().toImage();
  saveScreenshot(view, QStringLiteral("alignment-check-contours.png"));
  const qint64 blue = countColour(with, kPreviousContour), green = countColour(with, kCurrentContour);
  qInfo() << "contour pixels blue" << blue << "green" << green;
  QVERIFY(blue > 100 && green > 100);
  // Only the previous section has a mask: no green.
  RegisteredMasks partial = truthMasks(*m_data, view.frame()->downsample);
  partial.sections[2] = cv::Mat();
  view.setMasks({partial});
  settle(view);
  const QImage onlyBlue = view.canvas()->grab().toImage();
  QVERIFY(countColour(onlyBlue, kPreviousContour) > 100);
  QCOMPARE(countColour(onlyBlue, kCurrentContour), 0);
}

void AlignmentCheckEditTest::brushStrokeAndUndo() {
  AlignmentCheckView view;
  view.resize(1000, 760);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setRegistration(m_data->registered);
  view.setSection(1);
  view.setMode(CheckMode::Blend);
  settle(view);
  std::vector<std::vector<RegisteredMasks>> written;
  view.editor()->setSink([&](const std::vector<RegisteredMasks>& m) { written.push_back(m); });
  view.setEditing(true);
  view.setBrushRadius(6);
  const RoiSpec roi = m_data->registered->rois[0];
  QVERIFY(view.editor()->masksFor(roi) == nullptr);
  stroke(view.canvas(), {40, 40}, {100, 60});
  saveScreenshot(view, QStringLiteral("alignment-check-brush.png"));
  cv::Mat mask = view.editor()->mask(roi, 1);
  QCOMPARE(mask.size(), view.editor()->masksFor(roi)->maskSize());
  QCOMPARE(int(mask.at<uchar>(40, 40)), 255);
  QCOMPARE(int(mask.at<uchar>(50, 70)), 255);  // on the line between the points
  QCOMPARE(int(mask.at<uchar>(200, 200)), 0);
  QVERIFY(view.editor()->mask(roi, 0).empty());  // other sections untouched
  const int painted = cv::countNonZero(mask);
  // Shift erases part of it.
  stroke(view.canvas(), {40, 40}, {41, 40}, Qt::ShiftModifier);
  QCOMPARE(int(view.editor()->mask(roi, 1).at<uchar>(40, 40)), 0);
  QVERIFY(cv::countNonZero(view.editor()->mask(roi, 1)) < painted);
  // The write-back comes once, shortly after the strokes.
  QTRY_COMPARE_WITH_TIMEOUT(int(written.size()), 1, 3000);
  QCOMPARE(cv::countNonZero(written[0].at(0).sections.at(1)), cv::countNonZero(view.editor()->mask(roi, 1)));
  // Ctrl+Z in the view undoes the eraser, then the brush; Ctrl+Y redoes.
  view.canvas()->setFocus();
  QTest::keyClick(view.canvas(), Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(cv::countNonZero(view.editor()->mask(roi, 1)), painted);
  QTest::keyClick(view.canvas(), Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(view.editor()->mask(roi, 1).empty());
  QTest::keyClick(view.canvas(), Qt::Key_Y, Qt::ControlModifier);
  QCOMPARE(cv::countNonZero(view.editor()->mask(roi, 1)), painted);
  // The mask written first is not changed by later edits (copy on write).
  QVERIFY(cv::countNonZero(written[0].at(0).sections.at(1)) < painted);
}

void AlignmentCheckEditTest::dockWritesMasksBack() {
  MainWindow window;
  auto* dock = new AlignmentCheckDock(window);
  window.resize(1400, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  dock->dock()->raise();
  QVERIFY(sessiontest::attachResult(window, m_data->registered));
  AlignmentCheckView& view = *dock->view();
  QCOMPARE(view.sections(), 4);
  QVERIFY(!view.frame()->whole());  // the ROI, although the dock started without a registration
  settle(view);
  // PgDn in the view goes to the view, not to the main window's slice action.
  view.canvas()->setFocus();
  QTest::keyClick(view.canvas(), Qt::Key_PageDown);
  QCOMPARE(view.section(), 1);
  settle(view);
  view.setEditing(true);
  view.setBrushRadius(10);
  stroke(view.canvas(), {30, 30}, {60, 30});
  QTRY_COMPARE_WITH_TIMEOUT(int(window.session()->lumen().size()), 1, 3000);
  QVERIFY(window.session()->lumen()[0].origin == MaskOrigin::Drawn);  // painted where there was none
  const RegisteredMasks m = window.session()->lumenMasks()[0];
  QCOMPARE(m.roiName, m_data->registered->rois[0].name);
  QCOMPARE(int(m.sections.size()), 4);
  QVERIFY(cv::countNonZero(m.sections[1]) > 0);
  QTest::keyClick(view.canvas(), Qt::Key_Z, Qt::ControlModifier);
  QTRY_VERIFY_WITH_TIMEOUT(window.session()->lumen()[0].masks.sections[1].empty(), 3000);
  // A stroke just before the dock is hidden (or the window closed) is written at once.
  view.editor()->setCommitDelay(60000);
  stroke(view.canvas(), {30, 30}, {60, 30});
  QVERIFY(window.session()->lumen()[0].masks.sections[1].empty());
  dock->dock()->hide();
  QVERIFY(cv::countNonZero(window.session()->lumen()[0].masks.sections[1]) > 0);
  dock->dock()->show();
  dock->dock()->raise();
  // Masks from elsewhere replace the edited ones and the history.
  QVERIFY(sessiontest::attachMasks(window, {truthMasks(*m_data, view.frame()->downsample)}, MaskOrigin::Imported));
  QVERIFY(!view.editor()->undoStack()->canUndo());
  QVERIFY(!window.session()->lumen()[0].edited);
  // An edit of imported masks marks them edited; the Dice series says so.
  view.setEditing(true);
  stroke(view.canvas(), {30, 30}, {60, 30});
  view.editor()->commitNow();
  QVERIFY(window.session()->lumen()[0].edited);
  QVERIFY(window.session()->dice().at(0).source == DiceSource::Imported);
  QVERIFY(window.session()->dice().at(0).edited);
  view.setEditing(false);
  settle(view);
  saveScreenshot(window, QStringLiteral("alignment-check-main-window.png"));
  // A new registration clears the masks.
  QVERIFY(sessiontest::attachResult(window, m_data->registered));
  QVERIFY(view.editor()->masks().empty());
}

QTEST_MAIN(AlignmentCheckEditTest)
#include "AlignmentCheckEditTest.moc"
