// The slide view's latency changes (issue 4, viewport benchmark): the pyramid level may be drawn
// up to 1.4x enlarged, and arriving tiles repaint only their own rectangles. What the window
// system shows after such partial repaints must equal a complete render of the view.
#include <QScreen>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/io/SlideSource.h"
#include "ui/view/SlideView.h"

using namespace wsi;
using namespace wsi::ui;

namespace {

// Levels with downsample 1, 4, 16; colour = a gradient of the level-0 position plus a fine
// checker of the level's own pixels (so that a wrong level or a misplaced tile shows).
class PatternSlide : public SlideSource {
 public:
  PatternSlide(int size, int delayMs) : m_size(size), m_delayMs(delayMs) {}
  const std::string& path() const override { return m_path; }
  std::string vendor() const override { return "test"; }
  int levelCount() const override { return 3; }
  SlideLevel level(int i) const override {
    const double ds = std::pow(4.0, i);
    return SlideLevel{int64_t(m_size / ds), int64_t(m_size / ds), ds};
  }
  std::optional<double> mppX() const override { return 0.25; }
  std::optional<double> mppY() const override { return 0.25; }
  std::map<std::string, std::string> properties() const override { return {}; }
  cv::Mat readRegion(int lvl, const cv::Rect& rect) const override {
    if (m_delayMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(m_delayMs));
    const double ds = level(lvl).downsample;
    cv::Mat out(rect.size(), CV_8UC3);
    for (int y = 0; y < rect.height; ++y)
      for (int x = 0; x < rect.width; ++x) {
        const int X = rect.x + x, Y = rect.y + y;
        out.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(255.0 * X * ds / m_size),
                                            cv::saturate_cast<uchar>(255.0 * Y * ds / m_size),
                                            uchar(((X / 8 + Y / 8) % 2) ? 200 : 60 + 40 * lvl));
      }
    return out;
  }

 private:
  int m_size, m_delayMs;
  std::string m_path = "pattern";
};

// The largest per-channel difference between two images of the same size.
int maxDiff(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return 256;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  int worst = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c)
      worst = std::max({worst, std::abs(qRed(p[c]) - qRed(q[c])), std::abs(qGreen(p[c]) - qGreen(q[c])),
                        std::abs(qBlue(p[c]) - qBlue(q[c]))});
  }
  return worst;
}

}  // namespace

class ProjectViewportTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void choosesACoarserLevelUpTo1_4xEnlarged();
  void partialRepaintsComposeTheCompleteView();

 private:
  bool waitReady(SlideView& view, quint64 before);
};

void ProjectViewportTest::choosesACoarserLevelUpTo1_4xEnlarged() {
  auto slide = std::make_shared<PatternSlide>(4096, 0);
  SlideView view;
  view.resize(640, 480);
  view.setSlide(slide);
  const std::pair<double, int> cases[] = {
      {1.0, 0},       // 1:1
      {1 / 2.5, 0},   // level 1 would be 1.6x enlarged
      {1 / 3.0, 1},   // level 1 at 1.33x (the finest not coarser than the screen would be level 0)
      {1 / 4.0, 1},   // exactly level 1
      {1 / 11.0, 1},  // level 2 would be 1.45x enlarged
      {1 / 11.6, 2},  // level 2 at 1.38x
  };
  for (const auto& [scale, level] : cases) {
    view.setView(QPointF(2048, 2048), scale);
    if (std::abs(view.scale() - scale) > 1e-12) continue;  // outside the zoom range of this window
    QVERIFY2(
        view.currentLevel() == level,
        qPrintable(QStringLiteral("scale 1/%1: level %2, want %3").arg(1 / scale).arg(view.currentLevel()).arg(level)));
  }
}

bool ProjectViewportTest::waitReady(SlideView& view, quint64 before) {
  if (!QTest::qWaitFor([&] { return view.viewportsReady() > before && view.pendingTiles() == 0; }, 20000)) return false;
  QTest::qWait(50);  // the last partial repaint reaches the window
  return true;
}

void ProjectViewportTest::partialRepaintsComposeTheCompleteView() {
  // Fitted, the 16384² slide shows level 2; the steps below need levels 0 and 1, not cached yet.
  auto slide = std::make_shared<PatternSlide>(16384, 15);  // tiles arrive one by one
  SlideView view;
  view.resize(640, 480);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setSlide(slide);
  QVERIFY(waitReady(view, 0));
  QScreen* screen = view.screen();
  QVERIFY(screen);
  const struct {
    QPointF centre;
    double scale;
    QPointF pan;
  } steps[] = {{{5500, 9500}, 0.5, {0, 0}},
               {{5500, 9500}, 0.5, {300, -170}},
               {{12600, 4900}, 1 / 3.0, {0, 0}},
               {{12600, 4900}, 1 / 3.0, {-450, -250}}};
  int n = 0;
  for (const auto& step : steps) {
    const quint64 before = view.viewportsReady();
    if (step.pan.isNull()) view.setView(step.centre, step.scale);
    else view.panBy(step.pan);
    // The new tiles arrive after this, each repainting its own area.
    QVERIFY2(view.pendingTiles() > 0,
             qPrintable(QStringLiteral("step %1, level %2").arg(n + 1).arg(view.currentLevel())));
    QVERIFY(waitReady(view, before));
    const QImage shown = screen->grabWindow(view.winId()).toImage();
    const QImage full = view.grab().toImage();  // a complete paint
    shown.save(QStringLiteral(WSI_SCREENSHOT_DIR "/viewport-partial-%1.png").arg(++n));
    if (shown.isNull() || shown.size() != full.size()) QSKIP("this platform cannot grab the window's backing store");
    const int diff = maxDiff(shown, full);
    QVERIFY2(diff <= 1, qPrintable(QStringLiteral("step %1: shown and complete paint differ by %2").arg(n).arg(diff)));
  }
}

QTEST_MAIN(ProjectViewportTest)
#include "ProjectViewportTest.moc"
