// Frame time of the 3D vessel view while the user rotates it: a synthetic tube of ~N triangles in
// the real VesselView (VtkOpenGLBridge + VTK), rotated by synthetic left-button drags, one frame
// per mouse move. Run by hand under Xvfb (software GL), e.g.
//   QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1280x1024x24" build/<dir>/bench/wsi-vessel3d-frame-bench
//       [--triangles 100000] [--frames 300] [--width 800 --height 600]
// Prints the median, p95 and mean of the interval between frames (request -> VTK render -> blit ->
// Qt composition), and of VTK's own render time.
#include <QApplication>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "tests/ui/gl/Vessel3DTestData.h"
#include "ui/vessel3d/VesselView.h"
#include "ui/vessel3d/VtkOpenGLBridge.h"

using namespace wsi::ui;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  int triangles = 100000;
  int frames = 300;
  int width = 800, height = 600;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const int v = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--triangles")) o.triangles = v;
    if (!std::strcmp(argv[i], "--frames")) o.frames = v;
    if (!std::strcmp(argv[i], "--width")) o.width = v;
    if (!std::strcmp(argv[i], "--height")) o.height = v;
  }
  return o;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

void sendMouse(QWidget* w, QEvent::Type type, QPoint p, Qt::MouseButtons buttons) {
  QMouseEvent e(type, p, w->mapToGlobal(p), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

// One frame: a drag step, then the event loop until the bridge rendered.
double frame(VtkOpenGLBridge* gl, QPoint p) {
  const auto t0 = Clock::now();
  const long before = gl->framesRendered();
  sendMouse(gl, QEvent::MouseMove, p, Qt::LeftButton);
  while (gl->framesRendered() == before) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  QSurfaceFormat::setDefaultFormat(VtkOpenGLBridge::defaultFormat());
  QApplication app(argc, argv);
  // Sides × steps × 2 triangles: keep the tube's quads roughly square.
  const int sides = std::max(8, static_cast<int>(std::sqrt(o.triangles / 10.0)));
  const int steps = std::max(2, o.triangles / (2 * sides));
  VesselView view;
  view.resize(o.width, o.height);
  view.setSurfaces({{QStringLiteral("bench"), QColor(230, 90, 70), wsi::test::syntheticVessel(0, sides, steps)}});
  view.show();
  VtkOpenGLBridge* gl = view.registeredView();
  while (gl->framesRendered() == 0) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
  gl->makeCurrent();
  const auto* renderer =
      reinterpret_cast<const char*>(QOpenGLContext::currentContext()->functions()->glGetString(GL_RENDERER));
  std::printf("GL renderer: %s\nview %dx%d px, %ld triangles\n", renderer ? renderer : "?", gl->width(), gl->height(),
              view.triangleCount());
  gl->doneCurrent();

  vtkRenderer* ren = gl->renderWindow()->GetRenderers()->GetFirstRenderer();
  const QPoint c = gl->rect().center();
  sendMouse(gl, QEvent::MouseButtonPress, c, Qt::LeftButton);
  for (int i = 0; i < 10; ++i) frame(gl, c + QPoint(3 * (i % 40) - 60, 0));  // warm-up
  std::vector<double> interval, vtkRender, paint;
  const long framesBefore = gl->framesRendered();
  for (int i = 0; i < o.frames; ++i) {
    interval.push_back(frame(gl, c + QPoint(3 * (i % 40) - 60, (i / 40) % 2 ? 20 : -20)));
    vtkRender.push_back(1000 * ren->GetLastRenderTimeInSeconds());
    paint.push_back(gl->lastPaintMs());
  }
  sendMouse(gl, QEvent::MouseButtonRelease, c, Qt::NoButton);
  double sum = 0;
  for (double v : interval) sum += v;
  std::printf("frames: %d\nframe interval ms: median %.1f  p95 %.1f  mean %.1f  (%.1f fps at the median)\n", o.frames,
              percentile(interval, 0.5), percentile(interval, 0.95), sum / interval.size(),
              1000 / percentile(interval, 0.5));
  std::printf("paintGL ms:         median %.1f  p95 %.1f  (%ld paints for %d moves)\n", percentile(paint, 0.5),
              percentile(paint, 0.95), gl->framesRendered() - framesBefore, o.frames);
  std::printf("VTK render ms:      median %.1f  p95 %.1f\n", percentile(vtkRender, 0.5), percentile(vtkRender, 0.95));
  return 0;
}
