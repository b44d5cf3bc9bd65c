// The alignment check on a generated tiny stack registered with its ground-truth transforms:
// every section of the ROI is rendered in the reference frame (and registered neighbours are more
// alike than unregistered ones), each mode draws something else, the checkerboard alternates its
// sources, flags are listed, and the whole stack shows at low magnification. Screenshots of every
// mode go to WSI_SCREENSHOT_DIR.
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QTimer>
#include <QtTest>

#include "core/io/SlideFactory.h"
#include "core/register/StackRegistrar.h"
#include "tests/ui/AlignmentCheckTestData.h"
#include "ui/check/AlignmentCheckView.h"
#include "ui/check/CheckCanvas.h"
#include "ui/check/SectionRenderer.h"

using namespace wsi;
using namespace wsi::ui;
using namespace wsi::test;

class AlignmentCheckTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void rendersEveryRegisteredSection();
  void modesDrawDifferentImages();
  void checkerboardAlternatesSources();
  void listsFlaggedPairs();
  void wholeStackAtLowMagnification();
  void wholeStackThroughTheMergedField();
  void renderTimeAtLevel0();
  void staleRequestsAreDropped();
  void hiddenViewRendersNothing();
  void realRegistrationAligns();

 private:
  std::vector<QImage> renderAll(AlignmentCheckView& view);
  std::unique_ptr<CheckData> m_data;
};

static void settle(AlignmentCheckView& view) { QTRY_VERIFY_WITH_TIMEOUT(view.settled(), 30000); }

void AlignmentCheckTest::initTestCase() { m_data = makeCheckData(); }

std::vector<QImage> AlignmentCheckTest::renderAll(AlignmentCheckView& view) {
  std::vector<QImage> out;
  for (int s = 0; s < view.sections(); ++s) {
    view.setSection(s);
    [&] { settle(view); }();
    const auto img = view.renderer()->result(s).image;
    out.push_back(img ? *img : QImage());
  }
  return out;
}

void AlignmentCheckTest::rendersEveryRegisteredSection() {
  AlignmentCheckView view;
  view.resize(900, 700);
  view.show();
  view.setRegistration(m_data->registered);
  QCOMPARE(view.sections(), 4);
  QCOMPARE(view.frame()->downsample, 1.0);  // a small ROI is read at level 0
  const std::vector<QImage> reg = renderAll(view);
  view.setRegistration(m_data->unregistered);
  const std::vector<QImage> raw = renderAll(view);
  const cv::Rect box = m_data->registered->rois[0].box0;
  for (size_t s = 0; s < reg.size(); ++s) {
    QCOMPARE(reg[s].size(), QSize(box.width, box.height));
    const double tissue = nonWhiteFraction(reg[s]);
    QVERIFY2(tissue > 0.3, qPrintable(QStringLiteral("section %1: %2 non-white").arg(s).arg(tissue)));
  }
  for (size_t s = 1; s < reg.size(); ++s) {
    const double a = meanAbsDiff(reg[s], reg[s - 1]), b = meanAbsDiff(raw[s], raw[s - 1]);
    qInfo() << "pair" << s << "mean abs difference registered" << a << "unregistered" << b;
    QVERIFY2(a < 0.8 * b, qPrintable(QStringLiteral("pair %1: %2 vs %3").arg(s).arg(a).arg(b)));
  }
}

void AlignmentCheckTest::modesDrawDifferentImages() {
  AlignmentCheckView view;
  view.resize(1000, 760);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setRegistration(m_data->registered);
  view.setSection(1);
  settle(view);
  const std::vector<std::pair<CheckMode, QString>> modes = {{CheckMode::SideBySide, QStringLiteral("side-by-side")},
                                                            {CheckMode::Blend, QStringLiteral("blend")},
                                                            {CheckMode::Checkerboard, QStringLiteral("checkerboard")},
                                                            {CheckMode::Difference, QStringLiteral("difference")},
                                                            {CheckMode::Flicker, QStringLiteral("flicker")}};
  std::vector<QImage> shots;
  for (const auto& [mode, name] : modes) {
    view.setMode(mode);
    if (mode == CheckMode::Blend) view.setBlend(0.5);
    QTest::qWait(50);
    shots.push_back(view.canvas()->grab().toImage());
    saveScreenshot(view, QStringLiteral("alignment-check-%1.png").arg(name));
  }
  for (size_t i = 0; i < shots.size(); ++i)
    for (size_t j = i + 1; j < shots.size(); ++j)
      QVERIFY2(shots[i] != shots[j], qPrintable(modes[i].second + QStringLiteral(" == ") + modes[j].second));
  // Flicker alternates between the two sections (~2 Hz).
  const QImage first = view.canvas()->grab().toImage();
  QTRY_VERIFY_WITH_TIMEOUT(view.canvas()->grab().toImage() != first, 2000);
  // Keys switch modes while the view has the focus.
  view.canvas()->setFocus();
  QTest::keyClick(view.canvas(), Qt::Key_D);
  QCOMPARE(view.mode(), CheckMode::Difference);
  QTest::keyClick(view.canvas(), Qt::Key_BracketRight);
  QCOMPARE(view.section(), 2);
  QTest::keyClick(view.canvas(), Qt::Key_PageUp);
  QCOMPARE(view.section(), 1);
}

void AlignmentCheckTest::checkerboardAlternatesSources() {
  AlignmentCheckView view;
  view.show();
  view.setRegistration(m_data->registered);
  view.setSection(2);
  settle(view);
  view.setMode(CheckMode::Checkerboard);
  view.setTileSize(16);
  CheckContent c = view.canvas()->content();
  QVERIFY(c.current && c.previous);
  QImage out(c.imageSize, QImage::Format_RGB32);
  {
    QPainter p(&out);
    paintComposite(p, c);
  }
  const int t = 16;
  int checked = 0;
  for (int ty = 0; ty * t < out.height(); ++ty)
    for (int tx = 0; tx * t < out.width(); ++tx) {
      const QImage& expected = (tx + ty) % 2 == 0 ? *c.current : *c.previous;
      const QImage& other = (tx + ty) % 2 == 0 ? *c.previous : *c.current;
      bool sameAsExpected = true, differsFromOther = false;
      for (int y = ty * t; y < std::min(out.height(), (ty + 1) * t); ++y)
        for (int x = tx * t; x < std::min(out.width(), (tx + 1) * t); ++x) {
          sameAsExpected &= out.pixel(x, y) == expected.pixel(x, y);
          differsFromOther |= out.pixel(x, y) != other.pixel(x, y);
        }
      QVERIFY2(sameAsExpected, qPrintable(QStringLiteral("tile %1,%2").arg(tx).arg(ty)));
      checked += differsFromOther;
    }
  QVERIFY2(checked > 20, "the two sections hardly differ: the test says nothing");
}

void AlignmentCheckTest::listsFlaggedPairs() {
  AlignmentCheckView view;
  view.show();
  view.setRegistration(m_data->registered);
  QStringList items;
  for (int i = 0; i < view.flagList()->count(); ++i) items << view.flagList()->item(i)->text();
  qInfo() << items;
  QCOMPARE(items.size(), 2);
  QVERIFY(items[0].contains(QStringLiteral("2–3")) && items[0].contains(QStringLiteral("low confidence")));
  QVERIFY(items[1].contains(QStringLiteral("3–4")) && items[1].contains(QStringLiteral("few matches")));
  view.setSection(1);
  QVERIFY(view.pairFlagsLabel()->text().contains(QStringLiteral("no flags")));
  view.setSection(3);
  QVERIFY(view.pairFlagsLabel()->text().contains(QStringLiteral("few matches at level 0: 2")));
  // Clicking a flag shows its pair.
  view.setSection(0);
  Q_EMIT view.flagList()->itemClicked(view.flagList()->item(0));
  QCOMPARE(view.section(), 2);
}

void AlignmentCheckTest::wholeStackAtLowMagnification() {
  AlignmentCheckView view;
  view.resize(900, 700);
  view.show();
  view.setRegistration(m_data->registered);
  view.setRoi(-1);
  QVERIFY(view.frame()->whole());
  const std::vector<QImage> reg = renderAll(view);
  view.setRegistration(m_data->unregistered);
  view.setRoi(-1);
  const std::vector<QImage> raw = renderAll(view);
  for (size_t s = 0; s < reg.size(); ++s) {
    QVERIFY(std::max(reg[s].width(), reg[s].height()) <= 1500);
    QVERIFY(nonWhiteFraction(reg[s]) > 0.2);
  }
  for (size_t s = 1; s < reg.size(); ++s) QVERIFY(meanAbsDiff(reg[s], reg[s - 1]) < meanAbsDiff(raw[s], raw[s - 1]));
  view.setRegistration(m_data->registered);
  view.setRoi(-1);
  view.setSection(1);
  view.setMode(CheckMode::Blend);
  settle(view);
  saveScreenshot(view, QStringLiteral("alignment-check-whole-stack.png"));
}

// The whole stack through the merged field follows a ROI's own transform over its box; the
// whole-tissue choice does not (issue 14).
void AlignmentCheckTest::wholeStackThroughTheMergedField() {
  auto reg = std::make_shared<StackRegistration>(*m_data->registered);
  const cv::Rect box = reg->rois[0].box0;
  // Section 1's ROI placement 24 px to the right of the whole-tissue one (its pair is ok).
  reg->finalToRef[0][1] = compose(rigid(0, 24, 0), reg->wholeToRef[1]);
  AlignmentCheckView view;
  view.resize(900, 700);
  view.show();
  view.setRegistration(reg);
  const auto wholeImage = [&](int item) {
    view.setRoi(item);
    view.setSection(1);
    settle(view);
    const auto img = view.renderer()->result(1).image;
    return img ? *img : QImage();
  };
  const QImage merged = wholeImage(-1), whole = wholeImage(-2);
  QVERIFY(!merged.isNull() && !whole.isNull());
  QVERIFY(view.frame()->whole());
  const double ds = view.frame()->downsample;
  const QRect b(int(box.x / ds), int(box.y / ds), int(box.width / ds), int(box.height / ds));
  const QRect far(0, 0, std::max(1, b.x() / 3), std::max(1, b.y() / 3));  // a corner of the slide, far from the box
  QVERIFY2(meanAbsDiff(merged.copy(b), whole.copy(b)) > 3, "the field must follow the ROI over its box");
  QVERIFY(meanAbsDiff(merged.copy(far), whole.copy(far)) < meanAbsDiff(merged.copy(b), whole.copy(b)) / 3);
  // Over the box it is the ROI's own warp (the ROI frame's render at the same scale).
  const cv::Mat roiWarp = renderWarped(*openSlide(reg->files[1]), reg->finalToRef[0][1], ds,
                                       cv::Rect2d(b.x() * ds, b.y() * ds, b.width() * ds, b.height() * ds));
  const QImage roiImage = QImage(roiWarp.data, roiWarp.cols, roiWarp.rows, int(roiWarp.step), QImage::Format_RGB888)
                              .convertToFormat(QImage::Format_RGB32);
  qInfo() << "box: merged vs ROI warp" << meanAbsDiff(merged.copy(b), roiImage) << "whole vs ROI warp"
          << meanAbsDiff(whole.copy(b), roiImage) << "merged vs whole" << meanAbsDiff(merged.copy(b), whole.copy(b));
  QVERIFY(meanAbsDiff(merged.copy(b), roiImage) < meanAbsDiff(whole.copy(b), roiImage) / 3);
  view.setRoi(-1);
  view.setMode(CheckMode::Blend);
  settle(view);
  saveScreenshot(view, QStringLiteral("alignment-check-whole-stack-merged.png"));
}

void AlignmentCheckTest::renderTimeAtLevel0() {
  // The whole 1024² section as one ROI, read at level 0; the event loop keeps turning meanwhile
  // (the bound is loose like WorkflowTest's: the test machine is shared and often overloaded).
  auto reg = std::make_shared<StackRegistration>(*m_data->registered);
  reg->rois[0].box0 = cv::Rect(0, 0, 1024, 1024);
  AlignmentCheckView view;
  view.resize(1000, 760);
  view.show();
  view.setRegistration(reg);
  view.setResolution(1);
  QElapsedTimer gap;
  qint64 longestGap = 0;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] { longestGap = std::max(longestGap, gap.restart()); });
  tick.start(5);
  gap.start();
  std::vector<double> ms;
  for (int s = 0; s < view.sections(); ++s) {
    view.setSection(s);
    settle(view);
    ms.push_back(view.renderer()->result(s).milliseconds);
  }
  tick.stop();
  QElapsedTimer paint;
  paint.start();
  for (int i = 0; i < 5; ++i) view.canvas()->grab();
  qInfo() << "render ms per 1024² section at level 0 (worker time):" << ms << "; longest GUI gap" << longestGap
          << "ms; canvas paint" << paint.elapsed() / 5.0 << "ms";
  QCOMPARE(view.renderer()->result(0).image->size(), QSize(1024, 1024));
  QVERIFY2(longestGap < 250, "the GUI thread stalled while sections were rendered");
  // Big ROIs are rendered at a power-of-two downsample that keeps them within 2048 px.
  reg->rois[0].box0 = cv::Rect(0, 0, 5000, 3000);
  QCOMPARE(roiFrame(*reg, 0).downsample, 4.0);
  QCOMPARE(roiFrame(*reg, 0).imageSize(), cv::Size(1250, 750));
  QCOMPARE(roiFrame(*reg, 0, 2).downsample, 2.0);
}

void AlignmentCheckTest::staleRequestsAreDropped() {
  SectionRenderer renderer;
  renderer.setFrame(std::make_shared<CheckFrame>(roiFrame(*m_data->registered, 0)));
  QSignalSpy ready(&renderer, &SectionRenderer::sectionReady);
  renderer.request({0, 1, 2, 3});  // two workers: 0 and 1 start, 2 and 3 wait
  renderer.request({3});           // the user moved on: 2 is no longer wanted
  QTRY_VERIFY_WITH_TIMEOUT(renderer.idle(), 30000);
  QVERIFY(renderer.result(0).image && renderer.result(1).image && renderer.result(3).image);
  QVERIFY(!renderer.result(2).image);
  QCOMPARE(ready.count(), 3);
  // A new frame drops what is cached; results of the old one that arrive later are ignored.
  renderer.request({2});
  renderer.setFrame(std::make_shared<CheckFrame>(wholeFrame(*m_data->registered)));
  QTRY_VERIFY_WITH_TIMEOUT(renderer.idle(), 30000);
  QTest::qWait(50);
  QVERIFY(!renderer.result(2).image && !renderer.result(0).image);
}

void AlignmentCheckTest::hiddenViewRendersNothing() {
  AlignmentCheckView view;
  view.setRegistration(m_data->registered);
  QTest::qWait(300);
  QVERIFY(view.renderer()->idle() && !view.renderer()->result(0).image);
  view.show();
  settle(view);
  QVERIFY(view.renderer()->result(0).image);
}

void AlignmentCheckTest::realRegistrationAligns() {
  // The engine's own result on the same stack (about 1-2 s per pair).
  std::vector<std::string> files;
  for (const auto& s : m_data->truth.sections) files.push_back(s.file);
  const auto reg = std::make_shared<StackRegistration>(
      registerStack(files, m_data->registered->rois, RegistrationParams{}, Progress::none()));
  AlignmentCheckView view;
  view.show();
  view.setRegistration(reg);
  const std::vector<QImage> got = renderAll(view);
  view.setRegistration(m_data->unregistered);
  const std::vector<QImage> raw = renderAll(view);
  for (size_t s = 1; s < got.size(); ++s) {
    const double a = meanAbsDiff(got[s], got[s - 1]), b = meanAbsDiff(raw[s], raw[s - 1]);
    qInfo() << "engine registration, pair" << s << "mean abs difference" << a << "unregistered" << b;
    QVERIFY(a < 0.8 * b);
  }
}

QTEST_MAIN(AlignmentCheckTest)
#include "AlignmentCheckTest.moc"
