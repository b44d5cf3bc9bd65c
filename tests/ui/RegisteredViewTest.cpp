// View ▸ Registered Sections (issue 14): with a registration, the main view shows a section through
// its merged field in the reference frame — over a ROI's box that is the ROI's own transform — and
// toggles back to the original slide; the choice is remembered. A screenshot of the registered view
// goes to the build's tests/ui/screenshots/.
#include <QAction>
#include <QDir>
#include <QImage>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "core/common/Progress.h"
#include "core/field/RegisteredSlide.h"
#include "core/io/SlideFactory.h"
#include "core/metrics/GroundTruth.h"
#include "core/register/WarpedRegion.h"
#include "core/synth/StackGenerator.h"
#include "tests/ui/SessionTestSupport.h"
#include "ui/main/MainActions.h"
#include "ui/main/MainWindow.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

double meanAbsDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

bool slideHasStatusText(MainWindow& w, const QString& text) {
  for (const QLabel* l : w.statusBar()->findChildren<QLabel*>())
    if (l->text().contains(text)) return true;
  return false;
}

}  // namespace

class RegisteredViewTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase();
  void showsTheSectionThroughItsField();

 private:
  QTemporaryDir m_tmp;
  GroundTruth m_truth;
};

void RegisteredViewTest::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("WSIStackTest"));
  QCoreApplication::setApplicationName(QStringLiteral("wsistack-registered-view-test"));
  QSettings().clear();
  QVERIFY(m_tmp.isValid());
  const std::string dir = m_tmp.filePath(QStringLiteral("tiny")).toStdString();
  generateStack(synthPreset("tiny"), dir, Progress::none());
  m_truth = readGroundTruth(dir);
}

void RegisteredViewTest::showsTheSectionThroughItsField() {
  auto reg = sessiontest::registrationFromTruth(m_truth);
  // One ROI (the generator's boxes overlap, and where they do the field blends them).
  reg->rois.resize(1);
  reg->finalToRef.resize(1);
  reg->regionalToRef.resize(1);
  for (auto& p : reg->pairs) p.regional.resize(1);
  // ROI v1 of section 2 is placed 20 px further right than the whole tissue: the field follows it there.
  reg->finalToRef[0][1] = compose(rigid(0, 20, 0), reg->wholeToRef[1]);
  reg->regionalToRef[0][1] = reg->finalToRef[0][1];
  MainWindow w;
  w.resize(1100, 760);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QAction* toggle = w.actions()->registeredSections;
  QVERIFY(!toggle->isEnabled());  // no registration yet
  QVERIFY(sessiontest::attachResult(w, reg));
  QVERIFY(toggle->isEnabled());
  w.setCurrentSlice(1);
  SlideView* view = w.slideView();
  QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->slide()->path() == reg->files[1], 20000);
  QVERIFY(view->slide()->vendor() != "registered");  // the original slide
  QVERIFY(!w.showingRegistered());

  toggle->trigger();
  QVERIFY(w.showRegistered());
  QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->slide()->vendor() == "registered", 20000);
  QVERIFY(w.showingRegistered());
  QVERIFY(slideHasStatusText(w, QStringLiteral("registered")));
  QVERIFY(QSettings().value(QStringLiteral("view/registered")).toBool());
  // Over the ROI's box the registered slide is the section warped by the ROI's own transform.
  const cv::Rect box = reg->rois[0].box0;
  const SlidePtr section = openSlide(reg->files[1]);
  const cv::Mat shown = view->slide()->readRegion(0, box);
  const cv::Mat roiWarp = renderWarped(*section, reg->finalToRef[0][1], 1, cv::Rect2d(box));
  const cv::Mat wholeWarp = renderWarped(*section, reg->wholeToRef[1], 1, cv::Rect2d(box));
  const double toRoi = meanAbsDiff(shown, roiWarp), toWhole = meanAbsDiff(shown, wholeWarp);
  qInfo() << "registered view over the ROI box: vs the ROI's warp" << toRoi << ", vs the whole-tissue warp" << toWhole;
  QVERIFY(toRoi < 0.5);
  QVERIFY(toWhole > 5 * toRoi + 2);
  QTRY_VERIFY_WITH_TIMEOUT(view->pendingTiles() == 0, 20000);
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  w.grab().save(QStringLiteral(WSI_SCREENSHOT_DIR "/main-window-registered-sections.png"));

  // A new result with the ROI placed like the whole tissue: the view follows it.
  auto plain = sessiontest::registrationFromTruth(m_truth);
  QVERIFY(sessiontest::attachResult(w, plain));
  QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->slide()->vendor() == "registered" &&
                               meanAbsDiff(view->slide()->readRegion(0, box), wholeWarp) < 0.5,
                           20000);

  toggle->trigger();
  QVERIFY(!w.showRegistered());
  QTRY_VERIFY_WITH_TIMEOUT(view->slide() && view->slide()->vendor() == "generic-tiff", 20000);
  QVERIFY(!QSettings().value(QStringLiteral("view/registered")).toBool());
}

QTEST_MAIN(RegisteredViewTest)
#include "RegisteredViewTest.moc"
