#include "render/VtkRenderWidget.h"

#include <QtGui/qopengl.h>  // GL enums only (GL_DRAW_FRAMEBUFFER, ...): no GL functions, no GLEW to link
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QEvent>
#include <QOpenGLContext>
#include <QScopedValueRollback>
#include <QScreen>
#include <QSurfaceFormat>
#include <cmath>

namespace harley::ui {

namespace {

// vtkWindow's default DPI; VTK scales text and line widths by DPI / 72.
constexpr int kUnscaledDpi = 72;

}  // namespace

void VtkRenderWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  // VTK 9.1's OpenGL2 backend needs at least OpenGL 3.2 core.
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  // VTK's framebuffers and hidden-line / translucent passes expect a 24-bit depth and 8-bit stencil buffer.
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setSamples(0);  // VTK does its own multisampling (if any) in its render framebuffer
  QSurfaceFormat::setDefaultFormat(format);
}

VtkRenderWidget::VtkRenderWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      renderWindow_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  // The mesh view (a subclass or owner) drives the camera from Qt events itself; the widget must get keys.
  setFocusPolicy(Qt::StrongFocus);

  renderer_->SetBackground(0.12, 0.14, 0.18);
  renderWindow_->AddRenderer(renderer_);
  // No GL context exists before initializeGL: a Render() now must be a no-op, not a crash.
  renderWindow_->SetReadyForRendering(false);
  // VTK must not blit to the "hardware" buffer at the end of a frame: paintGL blits into Qt's FBO itself.
  renderWindow_->SetFrameBlitModeToNoBlit();
  // Frame() only raises WindowFrameEvent (which schedules our repaint) when SwapBuffers is on.
  renderWindow_->SetSwapBuffers(true);
  // Off-screen buffers would redirect VTK away from the framebuffers the blit in paintGL reads from.
  renderWindow_->SetUseOffScreenBuffers(false);
  // No interactor: mouse, wheel and keys are never forwarded to VTK.

  observerIds_[0] = renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                               &VtkRenderWidget::onRenderWindowEvent);
  observerIds_[1] = renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, this,
                                               &VtkRenderWidget::onRenderWindowEvent);
  observerIds_[2] =
      renderWindow_->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkRenderWidget::onRenderWindowEvent);
}

VtkRenderWidget::~VtkRenderWidget() {
  // Release while this object is still whole: QOpenGLWidget's destructor deletes the context afterwards, and
  // its aboutToBeDestroyed would otherwise reach a half-destroyed VtkRenderWidget.
  releaseContext();
  for (unsigned long id : observerIds_) {
    renderWindow_->RemoveObserver(id);
  }
}

vtkRenderer* VtkRenderWidget::renderer() const { return renderer_; }

vtkGenericOpenGLRenderWindow* VtkRenderWidget::renderWindow() const { return renderWindow_; }

void VtkRenderWidget::requestRender() {
  frameFresh_ = false;
  update();
}

QImage VtkRenderWidget::grabImage() {
  frameFresh_ = false;
  // grabFramebuffer() runs paintGL (so VTK renders and blits) and reads Qt's FBO back. On Qt 6.4 (checked
  // with an asymmetric scene by RenderWidgetTest) the read-back is already flipped to top-down rows, so the
  // image is returned as is; no mirrored() here.
  return grabFramebuffer();
}

double VtkRenderWidget::devicePixelRatioForVtk() const { return devicePixelRatioF(); }

QPointF VtkRenderWidget::toVtkDisplay(const QPointF& widgetPos) const {
  // VTK's display coordinates are device pixels counted from the bottom-left; Qt's are logical pixels counted
  // from the top-left.
  const double dpr = devicePixelRatioF();
  const double deviceHeight = (size() * dpr).height();  // the same rounding as the window size VTK gets
  return {widgetPos.x() * dpr, deviceHeight - 1.0 - widgetPos.y() * dpr};
}

void VtkRenderWidget::initializeGL() {
  // A docked or reparented widget gets a new context: drop whatever was bound to the old one first.
  if (boundContext_ != nullptr && boundContext_ != context()) {
    releaseContext();
  }
  boundContext_ = context();
  // QOpenGLWidget makes its context current on an offscreen surface; remember it so VTK can make the context
  // current again even after Qt called doneCurrent() (which clears QOpenGLContext::surface()).
  surface_ = context()->surface();

  // Wide lines are deprecated in a core profile: report 1 so VTK draws lines wider than that itself.
  renderWindow_->SetForceMaximumHardwareLineWidth(1);
  renderWindow_->SetReadyForRendering(true);
  // The context belongs to Qt: VTK must never create, make current on its own or destroy it.
  renderWindow_->SetOwnContext(false);
  // Everything VTK does for a fresh context (GLEW, its state tracker, capabilities).
  renderWindow_->OpenGLInitContext();

  // The context goes away on reparenting into another top-level window and on destruction: VTK's graphics
  // resources must be released while it still exists.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkRenderWidget::releaseContext,
          Qt::UniqueConnection);

  syncWindowSize();
  frameFresh_ = false;
}

void VtkRenderWidget::releaseContext() {
  if (boundContext_ == nullptr) {
    return;
  }
  disconnect(boundContext_, &QOpenGLContext::aboutToBeDestroyed, this, &VtkRenderWidget::releaseContext);
  if (surface_ != nullptr) {
    // Finalize() deletes VTK's buffers, textures and shaders: they belong to this context.
    boundContext_->makeCurrent(surface_);
  }
  renderWindow_->Finalize();
  // Until initializeGL runs again there is no context to render into.
  renderWindow_->SetReadyForRendering(false);
  if (QOpenGLContext::currentContext() == boundContext_) {
    boundContext_->doneCurrent();
  }
  boundContext_ = nullptr;
  surface_ = nullptr;
}

void VtkRenderWidget::resizeGL(int /*w*/, int /*h*/) {
  syncWindowSize();
  frameFresh_ = false;
}

bool VtkRenderWidget::event(QEvent* event) {
  const bool result = QOpenGLWidget::event(event);
  // Qt 6.4 has no DevicePixelRatioChange event: moving to a screen with another scale factor arrives as
  // ScreenChangeInternal (after which QOpenGLWidget recreates its FBO at the new ratio).
  if (event->type() == QEvent::ScreenChangeInternal) {
    syncWindowSize();
    frameFresh_ = false;
    update();
  }
  return result;
}

void VtkRenderWidget::syncWindowSize() {
  const double dpr = devicePixelRatioF();
  // VTK works in device pixels; Qt's widget size is in logical pixels.
  const QSize deviceSize = size() * dpr;
  int* current = renderWindow_->GetSize();
  if (current[0] != deviceSize.width() || current[1] != deviceSize.height()) {
    renderWindow_->SetSize(deviceSize.width(), deviceSize.height());
  }
  // The widget's FBO is the whole "window" as far as VTK is concerned.
  renderWindow_->SetPosition(0, 0);
  if (const QScreen* s = screen()) {
    const QSize screenSize = s->size() * dpr;
    renderWindow_->SetScreenSize(screenSize.width(), screenSize.height());
  }
  // Keep text and line widths the same logical size on high-DPI screens.
  const int dpi = static_cast<int>(std::lround(kUnscaledDpi * dpr));
  if (renderWindow_->GetDPI() != dpi) {
    renderWindow_->SetDPI(dpi);
  }
}

void VtkRenderWidget::paintGL() {
  if (!renderWindow_->GetReadyForRendering()) {
    return;
  }
  // Cheap guard: a ratio change that did not come with a resize still resizes VTK's framebuffers.
  syncWindowSize();

  vtkOpenGLState* state = renderWindow_->GetState();
  // Qt changed GL state behind VTK's back (its FBO, viewport, ...): make VTK's state cache re-read it, and
  // save it so Qt gets it back afterwards.
  state->Reset();
  state->Push();
  // Qt leaves GL_LESS; VTK's passes expect GL_LEQUAL.
  state->vtkglDepthFunc(GL_LEQUAL);
  state->vtkglEnable(GL_DEPTH_TEST);

  if (!frameFresh_) {
    // While painting, WindowFrameEvent must not schedule yet another update().
    const QScopedValueRollback<bool> guard(painting_, true);
    renderWindow_->Render();
  }
  frameFresh_ = false;
  // Observers of the render (progress, other widgets) may have switched contexts.
  if (QOpenGLContext::currentContext() != context()) {
    context()->makeCurrent(surface_);
  }

  // VTK 9.1 always renders into its own framebuffers; copy its display framebuffer into Qt's FBO.
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  state->vtkglDrawBuffer(GL_COLOR_ATTACHMENT0);
  // The scissor box restricts the blit (and the alpha clear) to whatever VTK's last viewport was.
  state->vtkglDisable(GL_SCISSOR_TEST);
  const int* renderSize = renderWindow_->GetRenderFramebuffer()->GetLastSize();
  const QSize deviceSize = size() * devicePixelRatioF();
  renderWindow_->BlitDisplayFramebuffer(0, 0, 0, renderSize[0], renderSize[1], 0, 0, deviceSize.width(),
                                        deviceSize.height(), GL_COLOR_BUFFER_BIT, GL_LINEAR);

  // VTK leaves alpha < 1 where the background is; Qt would then blend the widget with what is behind it
  // (seen with Mesa on Linux and on macOS), so force alpha to 1 without touching the colour.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  state->Pop();
}

void VtkRenderWidget::onRenderWindowEvent(vtkObject* /*caller*/, unsigned long eventId, void* callData) {
  switch (eventId) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Only the context, not QOpenGLWidget::makeCurrent(): that also rebinds Qt's FBO behind VTK's back and
      // the picture stays black.
      if (boundContext_ != nullptr && surface_ != nullptr) {
        boundContext_->makeCurrent(surface_);
      }
      break;
    case vtkCommand::WindowIsCurrentEvent:
      // VTK asks through the call data; without an answer it assumes "not current" and skips the render.
      *static_cast<bool*>(callData) =
          boundContext_ != nullptr && QOpenGLContext::currentContext() == boundContext_;
      break;
    case vtkCommand::WindowFrameEvent:
      // A frame VTK rendered outside paintGL (someone called Render()) must still reach the screen.
      if (!painting_ && renderWindow_->GetSwapBuffers()) {
        frameFresh_ = true;
        update();
      }
      break;
    default:
      break;
  }
}

}  // namespace harley::ui
