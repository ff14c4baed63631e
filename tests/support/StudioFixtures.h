#pragma once
// What the studio tests set up alike: a grid the engine made, a window in batch mode driven through its
// console, a shell command's output, a picture's colour count.
#include <QImage>
#include <QString>
#include <cstdint>
#include <memory>
#include <string>

#include "MainWindow.h"
#include "io/Grid.h"
#include "mesh/Mesh.h"

class vtkUnstructuredGrid;

namespace harley::test {

/// The rectangle [0,2] x [0,1] with `interior` random points (uniformPoints with `seed` in [0.02, 0.98]^2,
/// x stretched by 2), triangulated by the engine as a curve domain, as the exported grid numbers it.
Grid rectangleGrid(std::size_t interior, std::uint64_t seed);

/// A source file's path (support/TestData.h: sourcePath) in double quotes, as a console line takes it.
QString quotedSource(const char* path);

/// A test object's window and scratch folder, made anew for each test function: its init() slot checks
/// openWindow(), its cleanup() slot calls closeWindow().
class StudioWindowFixture {
 protected:
  /// A main window in batch mode (errors to standard error, no modal dialogs), shown, and a fresh scratch
  /// folder named after the running test function; false when the window was not exposed. `active`: the
  /// window is made the active one too (the window-wide shortcuts go to it).
  bool openWindow(bool active = false);
  void closeWindow() { window_.reset(); }
  /// Types `line` into the console and presses Return, as a user does.
  void typeOnly(const QString& line);
  /// The same, then waits until the job it started (if any) has ended.
  void type(const QString& line);

  std::unique_ptr<ui::MainWindow> window_;
  std::string dir_;
};

/// A .vtu's cells by type: the triangles (the mesh's cells) and the lines (its boundary edges, which the
/// registry's .vtu writes after the triangles since issue 18).
struct VtuCells {
  long long triangles = 0, lines = 0, others = 0;
};
VtuCells vtuCells(vtkUnstructuredGrid* grid);

/// The centroid of the mesh's largest cell (a place a click or an insertion hits for sure).
Point2 largestCellCentroid(const Mesh& mesh);

/// The edges of a mesh's cells with no cell across them, counted from the cells' neighbours.
std::size_t boundaryEdgeCount(const Mesh& mesh);

/// What a shell command writes to standard output and standard error, together.
std::string shellOutput(const std::string& command);

/// The distinct colours of every other pixel of every other row.
int distinctColours(const QImage& image);

}  // namespace harley::test
