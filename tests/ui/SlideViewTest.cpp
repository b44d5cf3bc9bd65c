// The tiled slide view on a synthetic in-memory pyramid: RGB conversion, the byte-bounded cache,
// stale requests dropped, painted pixels match the slide through the view transform, wheel zoom
// keeps the point under the cursor, drag pans, the GUI thread never waits for slow reads.
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <thread>

#include "core/io/SlideFactory.h"
#include "core/io/SlideSource.h"
#include "ui/view/SlideView.h"
#include "ui/view/TileCache.h"
#include "ui/view/TileLoader.h"

using namespace wsi;
using namespace wsi::ui;

namespace {
// A 3-level pyramid whose colour is a gradient of the level-0 position: R = 255 x/W, G = 255 y/H.
class GradientSlide : public SlideSource {
 public:
  GradientSlide(int size, int delayMs) : m_size(size), m_delayMs(delayMs) {}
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
    ++reads;
    if (m_delayMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(m_delayMs));
    const double ds = level(lvl).downsample;
    cv::Mat out(rect.size(), CV_8UC3);
    for (int y = 0; y < rect.height; ++y) {
      for (int x = 0; x < rect.width; ++x) {
        out.at<cv::Vec3b>(y, x) = expected((rect.x + x + 0.5) * ds, (rect.y + y + 0.5) * ds);
      }
    }
    return out;
  }
  cv::Vec3b expected(double x0, double y0) const {
    return cv::Vec3b(cv::saturate_cast<uchar>(255.0 * x0 / m_size), cv::saturate_cast<uchar>(255.0 * y0 / m_size), 128);
  }
  mutable std::atomic<int> reads{0};

 private:
  int m_size, m_delayMs;
  std::string m_path = "gradient";
};

TilePtr tileOf(int side) {
  QImage img(side, side, QImage::Format_RGB32);
  img.fill(Qt::red);
  return std::make_shared<const QImage>(img);
}
}  // namespace

class SlideViewTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void convertsRgbInRgbOrder();
  void cacheIsBoundedInBytesAndLru();
  void loaderDropsStaleRequests();
  void aNewSlideAtAFreedAddressGetsItsOwnTiles();
  void paintsTheSlideThroughTheTransform();
  void wheelZoomKeepsThePointUnderTheCursor();
  void dragPans();
  void neverWaitsForSlowReads();
  void paintsARealSlideInItsColours();
  void viewportLatency();
};

void SlideViewTest::convertsRgbInRgbOrder() {
  cv::Mat big(4, 5, CV_8UC3, cv::Scalar(0, 0, 0));
  big.at<cv::Vec3b>(1, 2) = cv::Vec3b(200, 10, 30);  // R, G, B
  const cv::Mat view = big(cv::Rect(1, 1, 3, 2));    // not continuous: step != cols * 3
  const QImage img = TileLoader::toQImage(view);
  QCOMPARE(img.size(), QSize(3, 2));
  QCOMPARE(img.pixelColor(1, 0), QColor(200, 10, 30));
  QCOMPARE(img.pixelColor(0, 1), QColor(0, 0, 0));
}

void SlideViewTest::cacheIsBoundedInBytesAndLru() {
  const size_t tileBytes = 64 * 64 * 4;
  TileCache cache(tileBytes * 4 + 1000);
  for (int i = 0; i < 4; ++i) cache.put(TileKey{0, 0, i, 0}, tileOf(64));
  QVERIFY(cache.get(TileKey{0, 0, 0, 0}));  // tile 0 becomes the most recent
  for (int i = 4; i < 10; ++i) cache.put(TileKey{0, 0, i, 0}, tileOf(64));
  QVERIFY(cache.bytes() <= cache.maxBytes());
  QVERIFY(cache.size() >= 2 && cache.size() <= 4);
  QVERIFY(cache.contains(TileKey{0, 0, 9, 0}));
  QVERIFY(!cache.contains(TileKey{0, 0, 1, 0}));
}

void SlideViewTest::loaderDropsStaleRequests() {
  auto slide = std::make_shared<GradientSlide>(4096, 40);
  TileLoader loader(2);
  QList<TileKey> got;
  connect(&loader, &TileLoader::tileLoaded, this, [&](const TileKey& k, const TilePtr&) { got << k; });
  std::vector<TileRequest> old, fresh;
  for (int i = 0; i < 20; ++i) old.push_back(TileRequest{TileKey{1, 0, i, 0}, slide, cv::Rect(i * 256, 0, 256, 256)});
  for (int i = 0; i < 3; ++i)
    fresh.push_back(TileRequest{TileKey{1, 0, i, 5}, slide, cv::Rect(i * 256, 1280, 256, 256)});
  loader.setWanted(old);
  QTest::qWait(10);
  loader.setWanted(fresh);  // the view moved: the old queue is dropped
  QTRY_VERIFY_WITH_TIMEOUT(std::count_if(got.begin(), got.end(), [](const TileKey& k) { return k.ty == 5; }) == 3,
                           5000);
  QTest::qWait(100);
  // At most the two reads already running when the view moved come from the old request.
  QVERIFY2(slide->reads <= 3 + 2, qPrintable(QString::number(slide->reads)));
  QCOMPARE(loader.queued(), 0);
}

namespace {
// A slide of one colour, to tell its tiles from a GradientSlide's.
class FlatSlide : public GradientSlide {
 public:
  FlatSlide() : GradientSlide(4096, 0) {}
  cv::Mat readRegion(int, const cv::Rect& rect) const override {
    return cv::Mat(rect.size(), CV_8UC3, cv::Scalar(0, 0, 255));
  }
};
}  // namespace

// Issue 16: the cache was keyed by the slide's address. A slide destroyed and a new one built in the
// same memory (placement new: the address is the same for sure) must not be shown with the old
// slide's tiles; the same living slide shown again keeps its id (and its tiles).
void SlideViewTest::aNewSlideAtAFreedAddressGetsItsOwnTiles() {
  alignas(std::max_align_t) static unsigned char storage[std::max(sizeof(GradientSlide), sizeof(FlatSlide))];
  const auto inPlace = [](SlideSource* s) { s->~SlideSource(); };  // the memory stays for the next one
  SlideView view;
  view.resize(400, 300);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  std::shared_ptr<const SlideSource> first(new (storage) GradientSlide(4096, 0), inPlace);
  view.setSlide(first);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 10000);
  const std::uint64_t firstId = view.slideId();
  const size_t tiles = view.cache().size();
  QVERIFY(tiles > 0);
  view.setSlide(nullptr);
  view.setSlide(first);  // the same living slide: same id, its tiles are still there
  QCOMPARE(view.slideId(), firstId);
  QCOMPARE(view.pendingTiles(), 0);
  view.setSlide(nullptr);
  view.clearTiles();                                       // drops the queued requests, which hold the slide too
  QTRY_VERIFY_WITH_TIMEOUT(first.use_count() == 1, 5000);  // and the running reads are done
  first.reset();                                           // destroyed now: the memory is free for the next slide
  std::shared_ptr<const SlideSource> second(new (storage) FlatSlide(), inPlace);
  QCOMPARE(static_cast<const void*>(second.get()), static_cast<const void*>(storage));
  view.setSlide(second);
  QVERIFY(view.slideId() != firstId);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 10000);
  const QColor c = view.grab().toImage().pixelColor(200, 150);
  QVERIFY2(c == QColor(0, 0, 255), qPrintable(c.name()));  // the flat slide's blue, not the old gradient
  view.clearTiles();
  QCOMPARE(view.cache().size(), size_t(0));
  second.reset();
}

void SlideViewTest::paintsTheSlideThroughTheTransform() {
  auto slide = std::make_shared<GradientSlide>(4096, 0);
  SlideView view;
  view.resize(640, 480);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  QSignalSpy ready(&view, &SlideView::viewportReady);
  view.setSlide(slide);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0 && ready.count() > 0, 10000);
  QCOMPARE(view.currentLevel(), 1);  // fitted: 4096 px in ~466 px is downsample 8.8; the finest level not above is 4
  view.setView(QPointF(1500, 2500), 0.5);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 10000);
  QCOMPARE(view.currentLevel(), 0);
  const QImage img = view.grab().toImage();
  for (const QPoint p : {QPoint(10, 10), QPoint(320, 240), QPoint(600, 400)}) {
    const QPointF p0 = view.widgetToLevel0(QPointF(p) + QPointF(0.5, 0.5));
    const cv::Vec3b want = slide->expected(p0.x(), p0.y());
    const QColor c = img.pixelColor(p);
    QVERIFY2(std::abs(c.red() - want[0]) <= 2 && std::abs(c.green() - want[1]) <= 2 && c.blue() == 128,
             qPrintable(QStringLiteral("at %1,%2: %3 %4 %5 want %6 %7")
                            .arg(p.x())
                            .arg(p.y())
                            .arg(c.red())
                            .arg(c.green())
                            .arg(c.blue())
                            .arg(want[0])
                            .arg(want[1])));
  }
}

void SlideViewTest::wheelZoomKeepsThePointUnderTheCursor() {
  auto slide = std::make_shared<GradientSlide>(4096, 0);
  SlideView view;
  view.resize(640, 480);
  view.setSlide(slide);
  const QPointF cursor(100, 300);
  const QPointF before = view.widgetToLevel0(cursor);
  const double s0 = view.scale();
  QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  QVERIFY(std::abs(view.scale() - s0 * 1.25 * 1.25) < 1e-9);
  const QPointF after = view.widgetToLevel0(cursor);
  QVERIFY(std::hypot(after.x() - before.x(), after.y() - before.y()) < 1e-6);
}

void SlideViewTest::dragPans() {
  auto slide = std::make_shared<GradientSlide>(4096, 0);
  SlideView view;
  view.resize(640, 480);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setSlide(slide);
  view.setView(QPointF(2000, 2000), 0.5);
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(300, 200));
  QTest::mouseMove(&view, QPoint(340, 230));
  QTest::mouseMove(&view, QPoint(400, 260));
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(400, 260));
  QVERIFY(std::abs(view.center0().x() - (2000 - 100 / 0.5)) < 1e-6);
  QVERIFY(std::abs(view.center0().y() - (2000 - 60 / 0.5)) < 1e-6);
}

void SlideViewTest::neverWaitsForSlowReads() {
  auto slide = std::make_shared<GradientSlide>(4096, 300);  // 300 ms per tile
  SlideView view;
  view.resize(640, 480);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  QElapsedTimer timer;
  timer.start();
  view.setSlide(slide);
  for (int i = 0; i < 20; ++i) {
    view.panBy(QPointF(13, 7));
    view.repaint();  // paints only what is cached
  }
  QVERIFY2(timer.elapsed() < 250, qPrintable(QString::number(timer.elapsed())));
  QVERIFY(view.pendingTiles() > 0);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 20000);
}

// A real H&E slide (OpenSlide): the painted view has the colours of readRegionAt over the same
// level-0 area (a swapped R/B would turn the pink stain blue).
void SlideViewTest::paintsARealSlideInItsColours() {
  const std::string path = WSI_SHARED_DATA_DIR "/slides/CMU-1-Small-Region.svs";
  if (!QFileInfo::exists(QString::fromStdString(path))) QSKIP("shared slide data not present");
  const SlidePtr slide = openSlide(path);
  SlideView view;
  view.resize(800, 600);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setSlide(slide);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 20000);
  const QImage img = view.grab().toImage().convertToFormat(QImage::Format_RGB888);
  img.save(QStringLiteral(WSI_SCREENSHOT_DIR "/slideview-real-slide.png"));
  const QRect w(300, 200, 200, 200);
  const QPointF a = view.widgetToLevel0(w.topLeft()), b = view.widgetToLevel0(w.bottomRight() + QPoint(1, 1));
  const cv::Rect rect0(int(a.x()), int(a.y()), int(b.x() - a.x()), int(b.y() - a.y()));
  const cv::Scalar want = cv::mean(slide->readRegionAt(1.0 / view.scale(), rect0));
  const cv::Mat painted(img.height(), img.width(), CV_8UC3, const_cast<uchar*>(img.constBits()),
                        size_t(img.bytesPerLine()));
  const cv::Scalar got = cv::mean(painted(cv::Rect(w.x(), w.y(), w.width(), w.height())));
  for (int c = 0; c < 3; ++c)
    QVERIFY2(std::abs(got[c] - want[c]) < 6,
             qPrintable(QStringLiteral("channel %1: %2 vs %3").arg(c).arg(got[c]).arg(want[c])));
}

// Not a test: the pan/zoom-request → complete-viewport latency on a real slide, when
// WSI_VIEW_BENCH_SLIDE names one (e.g. a 40000² `wsistack-cli synth --preset large` section).
void SlideViewTest::viewportLatency() {
  const QByteArray path = qgetenv("WSI_VIEW_BENCH_SLIDE");
  if (path.isEmpty()) QSKIP("set WSI_VIEW_BENCH_SLIDE to a slide to measure the viewport latency");
  const SlidePtr slide = openSlide(path.toStdString());
  SlideView view;
  view.resize(1200, 800);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setSlide(slide);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 30000);
  std::vector<double> pan, zoom, zoomCpu;
  double lastMs = 0;
  // CPU of the whole process (every thread) from the request to the finished viewport: the work a
  // jump costs, which unlike the latency hardly depends on the other load of the machine.
  auto cpuMs = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
  };
  connect(&view, &SlideView::viewportReady, this, [&](double ms) { lastMs = ms; });
  const cv::Size s = slide->levelSize(0);
  std::mt19937 rng(7);
  for (int i = 0; i < 60; ++i) {
    const quint64 before = view.viewportsReady();
    const double cpu0 = cpuMs();
    if (i % 3 == 0) {  // jump somewhere and zoom to a random scale between fit and 1:1
      const double scale = std::exp(std::uniform_real_distribution<double>(std::log(view.fitScale()), 0.0)(rng));
      view.setView(QPointF(std::uniform_int_distribution<int>(0, s.width)(rng),
                           std::uniform_int_distribution<int>(0, s.height)(rng)),
                   scale);
    } else {  // a pan step of 200-400 px as a drag does
      view.panBy(QPointF(std::uniform_int_distribution<int>(200, 400)(rng),
                         std::uniform_int_distribution<int>(-200, 200)(rng)));
    }
    // An event loop that ends with the viewport (QTRY/qWait would add their 10-50 ms sleeps).
    if (view.viewportsReady() == before) {
      QEventLoop loop;
      connect(&view, &SlideView::viewportReady, &loop, &QEventLoop::quit);
      QTimer::singleShot(30000, &loop, &QEventLoop::quit);
      loop.exec();
    }
    QVERIFY(view.viewportsReady() > before);
    (i % 3 == 0 ? zoom : pan).push_back(lastMs);
    if (i % 3 == 0) zoomCpu.push_back(cpuMs() - cpu0);
  }
  auto report = [](const char* what, std::vector<double> v) {
    std::sort(v.begin(), v.end());
    qInfo("%s: n=%zu median %.1f ms, p95 %.1f ms, max %.1f ms", what, v.size(), v[v.size() / 2],
          v[std::min(v.size() - 1, size_t(std::ceil(0.95 * double(v.size()))) - 1)], v.back());
  };
  // The paint alone, everything cached, at a zoom between two levels (tiles drawn scaled).
  view.setView(QPointF(s.width / 2.0, s.height / 2.0), 0.7);
  QTRY_VERIFY_WITH_TIMEOUT(view.pendingTiles() == 0, 30000);
  QElapsedTimer paint;
  paint.start();
  for (int i = 0; i < 10; ++i) view.repaint();
  qInfo("paint of a complete 1200x800 viewport at zoom 0.7: %.1f ms", paint.nsecsElapsed() / 1e7);
  report("pan", pan);
  report("jump+zoom", zoom);
  report("jump+zoom CPU time, all threads", zoomCpu);
}

QTEST_MAIN(SlideViewTest)
#include "SlideViewTest.moc"
