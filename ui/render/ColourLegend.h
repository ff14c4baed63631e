#pragma once
/// \file ColourLegend.h
/// The key to the colours of the view's field, at the view's right edge: the field's title over either a
/// colour ramp with five values along it (a continuous field) or one swatch per label with its number (a
/// categorical field: the parts of a partition). It is laid out in device pixels from its texts' measured
/// sizes before every frame, right-aligned inside the view, so no title or number runs past the view's edge
/// whatever the window's size (a batch screenshot's included); fitToView leaves its width free, so the
/// legend never covers the mesh after a fit.

#include <vtkSmartPointer.h>

#include <QString>
#include <array>
#include <vector>

class vtkActor2D;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;
class vtkScalarsToColors;
class vtkTextActor;
class vtkUnsignedCharArray;

namespace harley::ui {

class ColourLegend {
 public:
  /// One swatch of a categorical legend.
  struct Entry {
    QString label;
    std::array<double, 3> colour;  ///< RGB in 0..1
  };
  /// The most swatches listed; beyond them a last line says how many labels there are in all.
  static constexpr int kMaxEntries = 16;

  explicit ColourLegend(vtkRenderer* renderer);
  ~ColourLegend();
  ColourLegend(const ColourLegend&) = delete;
  ColourLegend& operator=(const ColourLegend&) = delete;

  /// A continuous field's key: `colours` maps [min, max] (the field's colour range).
  void showRamp(const QString& title, vtkScalarsToColors* colours, double min, double max);
  /// A categorical field's key: a swatch per entry (the first kMaxEntries of them).
  void showCategories(const QString& title, std::vector<Entry> entries);
  void hide();
  bool visible() const { return visible_; }
  bool categorical() const { return categorical_; }
  /// The swatches listed (categorical), and the values written along the ramp (continuous), as shown.
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t shownEntries() const { return shownEntries_; }
  const std::vector<QString>& rampLabels() const { return rampLabels_; }

  /// Lays the legend out in a viewport of `width` x `height` device pixels at `dpi` (72 is one device pixel
  /// per point). The view calls it before every frame and before fitting.
  void layout(int width, int height, int dpi);
  /// The legend's box in device pixels (origin bottom-left) as last laid out: x0, y0, x1, y1; all 0 when
  /// hidden.
  const std::array<double, 4>& box() const { return box_; }
  /// The width a fit must leave free at the view's right: the box and its margins (0 when hidden).
  double reservedWidth() const;

 private:
  void clearLabels();
  vtkTextActor* label(std::size_t k);

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkTextActor> title_;
  vtkSmartPointer<vtkActor2D> swatches_;
  vtkSmartPointer<vtkPolyData> swatchData_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  vtkSmartPointer<vtkScalarsToColors> colours_;
  std::vector<Entry> entries_;
  std::vector<QString> rampLabels_;
  std::size_t shownEntries_ = 0;
  double min_ = 0.0, max_ = 1.0;
  bool visible_ = false, categorical_ = false;
  std::array<double, 4> box_{};
  double margin_ = 0.0;
};

}  // namespace harley::ui
