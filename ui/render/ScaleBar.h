#pragma once
/// \file ScaleBar.h
/// A scale bar in the view's bottom-left corner: a bar of a round length in model units (1, 2 or 5 times a
/// power of ten) about 100 pixels long, with its length written over it. The view calls update() after
/// every camera change.

#include <vtkSmartPointer.h>

#include <QString>

class vtkActor2D;
class vtkPoints;
class vtkRenderer;
class vtkTextActor;

namespace harley::ui {

class ScaleBar {
 public:
  explicit ScaleBar(vtkRenderer* renderer);
  ~ScaleBar();
  void setVisible(bool on);
  bool visible() const { return visible_; }
  /// `modelPerPixel`: model units per device pixel; `dpr`: device pixels per logical pixel.
  void update(double modelPerPixel, double dpr);
  /// The bar's length in model units and in device pixels, and its label, as last updated.
  double length() const { return length_; }
  double pixels() const { return pixels_; }
  QString label() const { return label_; }

  /// The round length (1, 2 or 5 times a power of ten) not above `at most`.
  static double roundLength(double atMost);

 private:
  vtkSmartPointer<vtkActor2D> bar_;
  vtkSmartPointer<vtkTextActor> text_;
  vtkSmartPointer<vtkPoints> points_;
  bool visible_ = true;
  double length_ = 0.0, pixels_ = 0.0;
  QString label_;
};

}  // namespace harley::ui
