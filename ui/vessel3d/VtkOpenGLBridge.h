#pragma once
// The one bridge between Qt 6 and VTK: a QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow
// in Qt's own GL context (Debian's VTK Qt module is built for Qt 5 and must not be linked). The
// render window does not own the context: it asks the widget to make it current, VTK renders into
// its own framebuffer inside paintGL and the result is blitted into the widget's framebuffer.
// Qt mouse, wheel and key events go to a vtkGenericRenderWindowInteractor with a trackball camera
// style; the interactor never renders by itself, its render requests become update().
// Needs a default QSurfaceFormat of OpenGL 3.2 core (defaultFormat()) set before QApplication.
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace wsi::ui {

class VtkOpenGLBridge : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkOpenGLBridge(QWidget* parent = nullptr);
  ~VtkOpenGLBridge() override;

  // OpenGL 3.2 core, double buffered, 8-bit RGBA, depth 24, no multisampling.
  static QSurfaceFormat defaultFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  // Asks for a VTK render at the next paint (same as update()).
  void requestRender() { update(); }
  // Frames VTK rendered so far (tests and the frame benchmark count them).
  long framesRendered() const { return m_frames; }
  // Wall time of the last paintGL (VTK render + blit), ms.
  double lastPaintMs() const { return m_lastPaintMs; }

 Q_SIGNALS:
  void frameRendered();  // after each VTK render + blit, inside paintGL

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  void onWindowEvent(vtkObject* caller, unsigned long id, void* data);
  void onContextDestroyed();
  void releaseGl();
  void blitToWidget();
  void forwardMouse(QMouseEvent* e, unsigned long vtkEvent, bool repeat);
  void forwardKey(QKeyEvent* e, bool press);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
  bool m_glReady = false;
  bool m_inPaint = false;
  long m_frames = 0;
  double m_lastPaintMs = 0;
  int m_wheelAccumulator = 0;
};

}  // namespace wsi::ui
