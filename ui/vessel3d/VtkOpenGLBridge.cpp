#include "ui/vessel3d/VtkOpenGLBridge.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace wsi::ui {

namespace {

// VTK's GL state tracker must agree with what Qt left behind; Qt uses GL_LESS, VTK GL_LEQUAL.
void resetVtkState(vtkOpenGLState* state) {
  state->Reset();
  state->vtkglDepthFunc(GL_LEQUAL);
}

const char* keySym(int key) {
  switch (key) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_Plus: return "plus";
    case Qt::Key_Minus: return "minus";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    case Qt::Key_Escape: return "Escape";
    default: return nullptr;
  }
}

}  // namespace

VtkOpenGLBridge::VtkOpenGLBridge(QWidget* parent)
    : QOpenGLWidget(parent), m_window(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      m_interactor(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
  setMouseTracking(true);
  setMinimumSize(64, 64);

  // No GL until initializeGL; VTK renders into its own framebuffer and we blit it ourselves.
  m_window->SetReadyForRendering(false);
  m_window->SetFrameBlitModeToNoBlit();
  m_window->SetMultiSamples(0);
  for (unsigned long id :
       {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent})
    m_window->AddObserver(id, this, &VtkOpenGLBridge::onWindowEvent);

  m_interactor->SetRenderWindow(m_window);
  m_interactor->SetEnableRender(false);  // interactor renders become RenderEvent -> update()
  m_interactor->AddObserver(vtkCommand::RenderEvent, this, &VtkOpenGLBridge::onWindowEvent);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  m_interactor->SetInteractorStyle(style);
  m_interactor->Initialize();
}

VtkOpenGLBridge::~VtkOpenGLBridge() {
  if (context()) disconnect(context(), nullptr, this, nullptr);  // QOpenGLWidget's destructor emits it
  m_window->RemoveAllObservers();
  m_interactor->RemoveAllObservers();
  if (m_glReady) {
    makeCurrent();
    releaseGl();
    doneCurrent();
  }
  m_interactor->SetRenderWindow(nullptr);
}

vtkGenericOpenGLRenderWindow* VtkOpenGLBridge::renderWindow() const { return m_window; }

vtkGenericRenderWindowInteractor* VtkOpenGLBridge::interactor() const { return m_interactor; }

QSurfaceFormat VtkOpenGLBridge::defaultFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0);  // multisampling halves the frame rate on software GL
  return fmt;
}

void VtkOpenGLBridge::onWindowEvent(vtkObject*, unsigned long id, void* data) {
  switch (id) {
    case vtkCommand::WindowMakeCurrentEvent:
      if (QOpenGLContext::currentContext() != context()) makeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(data) = context() && QOpenGLContext::currentContext() == context();
      break;
    case vtkCommand::WindowFrameEvent:
    case vtkCommand::RenderEvent:
      if (!m_inPaint) update();  // a render asked for outside paintGL shows at the next paint
      break;
    default: break;
  }
}

void VtkOpenGLBridge::initializeGL() {
  // Called again when the widget moves to another top-level window (a floating dock): Qt then
  // made a new context and the resources of the old one were released in releaseGl().
  resetVtkState(m_window->GetState());
  m_window->SetOwnContext(false);
  m_window->SetReadyForRendering(true);
  m_window->OpenGLInitContext();
  m_glReady = true;
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkOpenGLBridge::onContextDestroyed,
          static_cast<Qt::ConnectionType>(Qt::UniqueConnection | Qt::DirectConnection));
}

void VtkOpenGLBridge::onContextDestroyed() {
  makeCurrent();
  releaseGl();
  doneCurrent();
}

void VtkOpenGLBridge::releaseGl() {
  if (!m_glReady) return;
  m_window->Finalize();
  m_window->SetReadyForRendering(false);
  m_glReady = false;
}

void VtkOpenGLBridge::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  m_interactor->UpdateSize(qRound(w * dpr), qRound(h * dpr));  // also sizes the render window
}

void VtkOpenGLBridge::paintGL() {
  if (!m_glReady) return;
  QElapsedTimer timer;
  timer.start();
  vtkOpenGLState* state = m_window->GetState();
  resetVtkState(state);
  state->Push();
  m_inPaint = true;
  m_window->Render();
  m_inPaint = false;
  makeCurrent();  // a progress callback during the render may have switched contexts
  blitToWidget();
  state->Pop();
  ++m_frames;
  m_lastPaintMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  Q_EMIT frameRendered();
}

void VtkOpenGLBridge::blitToWidget() {
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffer = GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &buffer);
  const bool scissor = f->glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
  if (scissor) {
    m_window->GetState()->vtkglDisable(GL_SCISSOR_TEST);
    f->glDisable(GL_SCISSOR_TEST);  // the scissor would clip the blit
  }
  const int* src = m_window->GetRenderFramebuffer()->GetLastSize();
  const qreal dpr = devicePixelRatioF();
  const int w = qRound(width() * dpr), h = qRound(height() * dpr);
  m_window->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // An alpha below 1 would blend the 3D view with what lies behind the window (Mesa, compositors).
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glViewport(0, 0, w, h);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (scissor) {
    m_window->GetState()->vtkglEnable(GL_SCISSOR_TEST);
    f->glEnable(GL_SCISSOR_TEST);
  }
}

void VtkOpenGLBridge::forwardMouse(QMouseEvent* e, unsigned long vtkEvent, bool repeat) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = e->position() * dpr;
  const auto mods = e->modifiers();
  m_interactor->SetEventInformationFlipY(qRound(p.x()), qRound(p.y()), (mods & Qt::ControlModifier) ? 1 : 0,
                                         (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat ? 1 : 0);
  m_interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
  m_interactor->InvokeEvent(vtkEvent, e);
}

void VtkOpenGLBridge::mousePressEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton: forwardMouse(e, vtkCommand::LeftButtonPressEvent, false); break;
    case Qt::MiddleButton: forwardMouse(e, vtkCommand::MiddleButtonPressEvent, false); break;
    case Qt::RightButton: forwardMouse(e, vtkCommand::RightButtonPressEvent, false); break;
    default: break;
  }
  e->accept();
}

void VtkOpenGLBridge::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) forwardMouse(e, vtkCommand::LeftButtonPressEvent, true);
  e->accept();
}

void VtkOpenGLBridge::mouseReleaseEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton: forwardMouse(e, vtkCommand::LeftButtonReleaseEvent, false); break;
    case Qt::MiddleButton: forwardMouse(e, vtkCommand::MiddleButtonReleaseEvent, false); break;
    case Qt::RightButton: forwardMouse(e, vtkCommand::RightButtonReleaseEvent, false); break;
    default: break;
  }
  e->accept();
}

void VtkOpenGLBridge::mouseMoveEvent(QMouseEvent* e) {
  forwardMouse(e, vtkCommand::MouseMoveEvent, false);
  e->accept();
}

void VtkOpenGLBridge::wheelEvent(QWheelEvent* e) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = e->position() * dpr;
  const auto mods = e->modifiers();
  m_interactor->SetEventInformationFlipY(qRound(p.x()), qRound(p.y()), (mods & Qt::ControlModifier) ? 1 : 0,
                                         (mods & Qt::ShiftModifier) ? 1 : 0);
  // One VTK wheel step per 120 units (a mouse notch); touchpads send smaller deltas.
  m_wheelAccumulator += e->angleDelta().y();
  while (m_wheelAccumulator >= 120) {
    m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
    m_wheelAccumulator -= 120;
  }
  while (m_wheelAccumulator <= -120) {
    m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
    m_wheelAccumulator += 120;
  }
  e->accept();
}

void VtkOpenGLBridge::forwardKey(QKeyEvent* e, bool press) {
  const QString text = e->text();
  char ascii = text.size() == 1 && text.at(0).unicode() < 128 ? static_cast<char>(text.at(0).unicode()) : 0;
  // The trackball style quits the program on 'e'/'q' and switches to stereo on '3': not here.
  if (ascii == 'e' || ascii == 'q' || ascii == 'E' || ascii == 'Q' || ascii == '3') return;
  const std::string letter(1, ascii);
  const char* sym = keySym(e->key());
  if (!sym && ascii) sym = letter.c_str();
  const auto mods = e->modifiers();
  m_interactor->SetKeyEventInformation((mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, ascii,
                                       e->count(), sym);
  m_interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
  if (press) {
    m_interactor->InvokeEvent(vtkCommand::KeyPressEvent, e);
    if (ascii) m_interactor->InvokeEvent(vtkCommand::CharEvent, e);
  } else {
    m_interactor->InvokeEvent(vtkCommand::KeyReleaseEvent, e);
  }
}

void VtkOpenGLBridge::keyPressEvent(QKeyEvent* e) {
  forwardKey(e, true);
  e->accept();
}

void VtkOpenGLBridge::keyReleaseEvent(QKeyEvent* e) {
  forwardKey(e, false);
  e->accept();
}

void VtkOpenGLBridge::enterEvent(QEnterEvent* e) {
  m_interactor->InvokeEvent(vtkCommand::EnterEvent, e);
  QOpenGLWidget::enterEvent(e);
}

void VtkOpenGLBridge::leaveEvent(QEvent* e) {
  m_interactor->InvokeEvent(vtkCommand::LeaveEvent, e);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace wsi::ui
