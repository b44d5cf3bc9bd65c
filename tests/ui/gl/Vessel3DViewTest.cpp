// The 3D vessel view under Xvfb (xcb platform, Mesa software GL): the surface is visible, mouse
// drags, the wheel and the z-scale change the rendered image, before/after shows two views, and
// no Qt 5 library is mapped into the process.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSurfaceFormat>
#include <QTest>
#include <QWheelEvent>
#include <cmath>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "tests/ui/gl/Vessel3DTestData.h"
#include "ui/vessel3d/VesselView.h"
#include "ui/vessel3d/VtkOpenGLBridge.h"

using namespace wsi::ui;

namespace {

// Fraction of pixels whose colour differs from `ref` by more than `tol` in some channel.
double differingFraction(const QImage& a, const QImage& ref, int tol = 24) {
  if (a.size() != ref.size() || a.isNull()) return -1;
  long n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = ref.pixel(x, y);
      if (std::abs(qRed(p) - qRed(q)) > tol || std::abs(qGreen(p) - qGreen(q)) > tol ||
          std::abs(qBlue(p) - qBlue(q)) > tol)
        ++n;
    }
  return static_cast<double>(n) / (a.width() * a.height());
}

void save(const QImage& image, const QString& name) {
  QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
  image.save(QStringLiteral(WSI_SCREENSHOT_DIR "/") + name + QStringLiteral(".png"));
}

std::vector<VesselSurface> oneVessel(double shift = 0) {
  return {{QStringLiteral("vessel 1"), QColor(230, 90, 70), wsi::test::syntheticVessel(shift)}};
}

}  // namespace

class Vessel3DViewTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void init() {
    m_view = std::make_unique<VesselView>();
    m_view->resize(700, 520);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
  }
  void cleanup() { m_view.reset(); }

  void showsSurface() {
    const QImage empty = m_view->grabImage();
    m_view->setSurfaces(oneVessel());
    const QImage shown = m_view->grabImage();
    save(empty, QStringLiteral("vessel3d_empty"));
    save(shown, QStringLiteral("vessel3d_surface"));
    QVERIFY(!shown.isNull());
    const double covered = differingFraction(shown, empty);
    qInfo("surface covers %.1f %% of the view", 100 * covered);
    QVERIFY2(covered > 0.05, qPrintable(QString::number(covered)));
    QCOMPARE(m_view->registeredView()->framesRendered() > 0, true);
  }

  void mouseDragRotates() {
    m_view->setSurfaces(oneVessel());
    VtkOpenGLBridge* gl = m_view->registeredView();
    const QImage before = m_view->grabImage();
    double before3[3];
    vtkCamera* camera = gl->renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
    camera->GetPosition(before3);
    const QPoint c = gl->rect().center();
    QTest::mousePress(gl, Qt::LeftButton, {}, c);
    for (int i = 1; i <= 10; ++i) QTest::mouseMove(gl, c + QPoint(12 * i, 4 * i));
    QTest::mouseRelease(gl, Qt::LeftButton, {}, c + QPoint(120, 40));
    double after3[3];
    camera->GetPosition(after3);
    const QImage after = m_view->grabImage();
    save(after, QStringLiteral("vessel3d_rotated"));
    const double moved = std::hypot(after3[0] - before3[0], after3[1] - before3[1], after3[2] - before3[2]);
    QVERIFY2(moved > 1, qPrintable(QString::number(moved)));
    const double changed = differingFraction(after, before);
    qInfo("drag changed %.1f %% of the pixels", 100 * changed);
    QVERIFY2(changed > 0.02, qPrintable(QString::number(changed)));
  }

  void wheelZooms() {
    m_view->setSurfaces(oneVessel());
    VtkOpenGLBridge* gl = m_view->registeredView();
    const QImage before = m_view->grabImage();
    const QPointF c = gl->rect().center();
    for (int i = 0; i < 3; ++i) {
      QWheelEvent wheel(c, gl->mapToGlobal(c), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                        Qt::NoScrollPhase, false);
      QCoreApplication::sendEvent(gl, &wheel);
    }
    const QImage after = m_view->grabImage();
    save(after, QStringLiteral("vessel3d_zoomed"));
    const double grown = differingFraction(after, before);
    QVERIFY2(grown > 0.02, qPrintable(QString::number(grown)));
  }

  void zScaleChangesImage() {
    m_view->setSurfaces(oneVessel());
    const QImage before = m_view->grabImage();
    m_view->setZScale(3);
    QCOMPARE(m_view->zScale(), 3.0);
    const QImage after = m_view->grabImage();
    save(after, QStringLiteral("vessel3d_zscale3"));
    const double changed = differingFraction(after, before);
    qInfo("z-scale x3 changed %.1f %% of the pixels", 100 * changed);
    QVERIFY2(changed > 0.02, qPrintable(QString::number(changed)));
  }

  void beforeAfterShowsBothStacks() {
    m_view->setSurfaces(oneVessel(), oneVessel(60));
    QVERIFY(m_view->hasUnregistered());
    m_view->setBeforeAfter(true);
    QTRY_VERIFY(m_view->unregisteredView()->isVisible());
    const QImage both = m_view->grabImage();
    save(both, QStringLiteral("vessel3d_before_after"));
    const QImage left = both.copy(0, 0, m_view->unregisteredView()->width(), both.height());
    const QImage right = both.copy(both.width() - m_view->registeredView()->width(), 0,
                                   m_view->registeredView()->width(), both.height());
    QVERIFY(both.width() >= left.width() + right.width());
    // Each half shows a surface: compare with the same views empty.
    m_view->setSurfaces({}, {});
    const QImage emptyBoth = m_view->grabImage();
    QCOMPARE(emptyBoth.size(), both.size());
    const double l = differingFraction(left, emptyBoth.copy(0, 0, left.width(), left.height()));
    const double r =
        differingFraction(right, emptyBoth.copy(both.width() - right.width(), 0, right.width(), right.height()));
    qInfo("before/after: %.1f %% and %.1f %% covered", 100 * l, 100 * r);
    QVERIFY(l > 0.03);
    QVERIFY(r > 0.03);
  }

  void screenshotToPng() {
    m_view->setSurfaces(oneVessel());
    const QString path = QStringLiteral(WSI_SCREENSHOT_DIR "/vessel3d_saved.png");
    QDir().mkpath(QStringLiteral(WSI_SCREENSHOT_DIR));
    QFile::remove(path);
    QVERIFY(m_view->saveScreenshot(path));
    const QImage back(path);
    QCOMPARE(back.size(), m_view->registeredView()->size() * m_view->registeredView()->devicePixelRatioF());
  }

  void noQt5Mapped() {
    QFile maps(QStringLiteral("/proc/self/maps"));
    QVERIFY(maps.open(QIODevice::ReadOnly));
    const QByteArray text = maps.readAll();
    QVERIFY2(!text.contains("libQt5"), "a Qt 5 library is mapped into the process");
    QVERIFY(text.contains("libQt6OpenGLWidgets"));
    QVERIFY(text.contains("libvtkRenderingOpenGL2"));
  }

 private:
  std::unique_ptr<VesselView> m_view;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(VtkOpenGLBridge::defaultFormat());
  QApplication app(argc, argv);
  Vessel3DViewTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "Vessel3DViewTest.moc"
