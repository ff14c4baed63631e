#include "support/StudioFixtures.h"

#include <vtkCellType.h>
#include <vtkUnstructuredGrid.h>

#include <QLineEdit>
#include <QSet>
#include <QTest>
#include <cstdio>

#include "domain/DomainTriangulation.h"
#include "mesh/GridConversion.h"
#include "model/EngineJob.h"
#include "panels/ConsolePanel.h"
#include "support/Generators.h"
#include "support/TestData.h"

namespace harley::test {

Grid rectangleGrid(std::size_t interior, std::uint64_t seed) {
  std::vector<Point2> points = uniformPoints(interior, seed, 0.02, 0.98);
  for (Point2& p : points) p.x *= 2.0;
  const std::vector<std::vector<Point2>> rectangle = {{{0, 0}, {2, 0}, {2, 1}, {0, 1}}};
  const Domain domain = triangulateDomain(rectangle, {true}, points, {});
  std::vector<std::vector<VertexId>> curves;
  for (const DomainCurve& c : domain.curves) curves.push_back(c.vertices);
  return gridFromDomain(domain.mesh, curves);
}

QString quotedSource(const char* path) { return "\"" + QString::fromStdString(sourcePath(path)) + "\""; }

bool StudioWindowFixture::openWindow(bool active) {
  window_ = std::make_unique<ui::MainWindow>();
  window_->setBatchMode(true);
  window_->show();
  dir_ = scratchDirectory(QTest::currentTestFunction());
  if (!QTest::qWaitForWindowExposed(window_.get())) return false;
  if (!active) return true;
  window_->activateWindow();
  return QTest::qWaitForWindowActive(window_.get());
}

void StudioWindowFixture::typeOnly(const QString& line) {
  QLineEdit* input = window_->consolePanel()->input();
  input->setFocus();
  QTest::keyClicks(input, line);
  QTest::keyClick(input, Qt::Key_Return);
}

void StudioWindowFixture::type(const QString& line) {
  typeOnly(line);
  QTRY_VERIFY(!window_->job()->isRunning());
}

std::string shellOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen(("{ " + command + "; } 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  return colours.size();
}

VtuCells vtuCells(vtkUnstructuredGrid* grid) {
  VtuCells counts;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int type = grid->GetCellType(c);
    (type == VTK_TRIANGLE ? counts.triangles : type == VTK_LINE ? counts.lines : counts.others) += 1;
  }
  return counts;
}

Point2 largestCellCentroid(const Mesh& m) {
  double area = 0;
  Point2 best{0, 0};
  for (TriangleId t = 0; t < m.triangleSlotCount(); ++t) {
    if (!m.isCell(t)) continue;
    const Triangle& T = m.triangle(t);
    const Point2 &a = m.point(T.v[0]), &b = m.point(T.v[1]), &c = m.point(T.v[2]);
    const double A = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    if (A > area) area = A, best = {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
  }
  return best;
}

std::size_t boundaryEdgeCount(const Mesh& mesh) {
  std::size_t edges = 0;
  for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t)
    if (mesh.isCell(t))
      for (int i = 0; i < 3; ++i) edges += !mesh.isCell(mesh.triangle(t).n[i]);
  return edges;
}

}  // namespace harley::test
