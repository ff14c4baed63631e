#pragma once

// The render bridge: a QOpenGLWidget that hosts a VTK 9.1 render window.
// Debian 12's VTK Qt module (QVTKOpenGLNativeWidget) is built against Qt5, and linking it into this Qt6
// program would mix two Qt versions, so the studio owns this small bridge instead. It is the only place in
// the program that issues OpenGL calls; everything else talks to the vtkRenderer / camera and calls
// requestRender().

#include <vtkSmartPointer.h>

#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>

class QOpenGLContext;
class QSurface;
class vtkGenericOpenGLRenderWindow;
class vtkObject;
class vtkRenderer;

namespace harley::ui {

class VtkRenderWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkRenderWidget(QWidget* parent = nullptr);
  ~VtkRenderWidget() override;

  VtkRenderWidget(const VtkRenderWidget&) = delete;
  VtkRenderWidget& operator=(const VtkRenderWidget&) = delete;

  // Installs the default QSurfaceFormat VTK 9.1 needs (OpenGL 3.2 core, depth 24, stencil 8). Call it before
  // constructing QApplication: Qt reads the default format when it creates its shared contexts.
  static void setDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;

  // Marks the VTK picture out of date and schedules a repaint; the render happens in paintGL.
  void requestRender();

  // Renders now and returns the widget's picture, upright, sized in device pixels. Null before the widget
  // could create its OpenGL context.
  QImage grabImage();

  // The factor between widget (logical) pixels and VTK's (device) pixels.
  double devicePixelRatioForVtk() const;

  // Qt widget position -> VTK display coordinates: device pixels with the origin at the bottom-left.
  QPointF toVtkDisplay(const QPointF& widgetPos) const;

  // A painted frame is announced by QOpenGLWidget::frameSwapped().

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  bool event(QEvent* event) override;

 private:
  void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void releaseContext();
  void syncWindowSize();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkSmartPointer<vtkRenderer> renderer_;
  unsigned long observerIds_[3] = {0, 0, 0};
  QOpenGLContext* boundContext_ = nullptr;  // the context VTK was initialised in (not owned)
  QSurface* surface_ = nullptr;             // that context's surface (QOpenGLWidget's offscreen surface)
  bool painting_ = false;
  bool frameFresh_ = false;  // VTK rendered outside paintGL since the last paint: paintGL need only blit
};

}  // namespace harley::ui
