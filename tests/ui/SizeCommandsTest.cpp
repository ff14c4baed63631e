// The size field in the studio (issue 19) through its commands, typed in the console with real key events:
// each part set with harley's own value text; a bad part (a size of 0, a ratio below 1, a curve the input
// does not have) refused with the option and the curve named, the settings unchanged; the size-field file
// written byte for byte as harley reads it and read back; the settings in the session's JSON; and
// refine-size refining the mesh until every cell's longest edge is at most 1.4 h at its centroid (checked
// here from the cells' corners), while a field that cannot be built leaves the document as it was.
#include <QLineEdit>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "MainWindow.h"
#include "model/EngineJob.h"
#include "model/OperationSettings.h"
#include "panels/ConsolePanel.h"
#include "size/BuildSizeField.h"
#include "size/SizeSpecText.h"
#include "support/StudioFixtures.h"
#include "support/StudioTestMain.h"
#include "support/TestData.h"

using namespace harley;
using namespace harley::ui;

namespace {

std::string inQuotes(const std::string& path) { return "\"" + path + "\""; }

}  // namespace

class SizeCommandsTest : public QObject, public test::StudioWindowFixture {
  Q_OBJECT

  // Types `line` into the console and presses Return; waits for a job it started.
  void type(const QString& line) {
    QLineEdit* input = window_->consolePanel()->input();
    input->setFocus();
    QTest::keyClicks(input, line);
    QTest::keyClick(input, Qt::Key_Return);
    window_->job()->waitForOutcome();
    QCoreApplication::processEvents();
  }
  QString transcript() const { return window_->consolePanel()->transcript(); }
  std::string sizeText() const { return sizeFieldText(window_->operationSettings()->size().spec); }

  // The three-element airfoil of case 3, triangulated.
  void openCase3() {
    const std::string path = test::sourcePath("examples/case3.input");
    type("open " + QString::fromStdString(inQuotes(path)));
    type("triangulate maxmin");
    QVERIFY(window_->document()->hasMesh());
  }

 private slots:
  void init() { QVERIFY(openWindow()); }
  void cleanup() { closeWindow(); }

  void typedPartsSetTheFieldAndBadOnesChangeNothing() {
    openCase3();
    type("attractor curve:2:0.01:0.1:0.5:2");
    type("size-disc 0.5,0,0.3:0.02:1");
    type("size-box -1,-1,0,1:0.05:0.5");
    type("size-expr \"0.2 + 0.01 * x\"");
    type("size-max 0.6");
    type("grading 1.3");
    const SizeSpec& spec = window_->operationSettings()->size().spec;
    QCOMPARE(spec.attractors.size(), std::size_t(1));
    QCOMPARE(spec.attractors[0].curve, std::size_t(2));
    QCOMPARE(spec.attractors[0].distMax, 2.0);
    QCOMPARE(spec.discs.size(), std::size_t(1));
    QCOMPARE(spec.discs[0].radius, 0.3);
    QCOMPARE(spec.boxes.size(), std::size_t(1));
    QCOMPARE(spec.expressions, std::vector<std::string>{"0.2 + 0.01 * x"});
    QCOMPARE(*spec.sizeMax, 0.6);
    QCOMPARE(spec.grading, 1.3);
    QVERIFY2(transcript().contains("grading 1.3; the size field: max 0.6, 1 attractor, 1 box, 1 disc, "
                                   "1 expression, grading 1.3"),
             qPrintable(transcript()));

    const std::string before = sizeText();
    const std::pair<QString, QString> refused[] = {
        {"attractor curve:9:0.01:0.1:0.5:2",
         "--attractor curve:9:0.01:0.1:0.5:2: there is no curve 9 (the input has 4 curves)"},
        {"size-max 0", "--size-max: a size must be a positive number, not 0"},
        {"size-min -1", "--size-min: a size must be a positive number, not -1"},
        {"grading 0.8", "--grading 0.8: the ratio must be at least 1 (1 keeps the size constant)"},
        {"size-disc 0,0,1:0:1", "--size-disc 0,0,1:0:1: a size must be a positive number, not 0"},
        {"curve-spacing 7:0.1", "--curve-spacing 7:0.1: there is no curve 7 (the input has 4 curves)"},
        {"size-box 0,0,1", "--size-box takes X0,Y0,X1,Y1:H:W, not \"0,0,1\""},
    };
    for (const auto& [line, message] : refused) {
      type(line);
      const QString command = line.section(' ', 0, 0);
      QVERIFY2(transcript().contains("\n" + command + ": " + message), qPrintable(transcript()));
      QCOMPARE(sizeText(), before);
    }
    type("clear-size");
    QVERIFY(window_->operationSettings()->size().spec.empty());
  }

  // save-size-field writes the file harley reads; size-field reads it back into the same parts.
  void theSizeFieldFileRoundTrips() {
    openCase3();
    type("attractor point:0.25,0.5:0.01:0.1:0.3:1");
    type("size-disc 1,0,0.2:0.03:0.4");
    type("curve-spacing 2:0.01");
    const std::string path = dir_ + "/studio.size";
    type("save-size-field " + QString::fromStdString(inQuotes(path)));
    QVERIFY2(transcript().contains("Wrote " + QString::fromStdString(path)), qPrintable(transcript()));
    const std::string written = test::readFile(path);
    QCOMPARE(written, sizeText());
    QCOMPARE(sizeFieldText(readSizeFieldFile(path)), written);  // harley's reader gives the same parts
    type("clear-size");
    QVERIFY(window_->operationSettings()->size().spec.empty());
    type("size-field " + QString::fromStdString(inQuotes(path)));
    QCOMPARE(sizeText(), written);
    // A bad file: its line named, the settings unchanged.
    const std::string bad = dir_ + "/bad.size";
    test::writeFile(bad, "harley-size-field 1\nsize-disc 1,2:0.1:1\n");
    type("size-field " + QString::fromStdString(inQuotes(bad)));
    QVERIFY2(transcript().contains(QString::fromStdString(bad) +
                                   ":2: --size-disc takes X,Y,R:H:W, not \"1,2:0.1:1\""),
             qPrintable(transcript()));
    QCOMPARE(sizeText(), written);
  }

  // The settings travel with the session's JSON, as the other operations' do.
  void theSettingsTravelAsJson() {
    SizeSpec spec;
    applySizeOption("attractor", "curve:1:0.01:0.1:0.5:2", spec);
    applySizeOption("size-disc", "0.1,0.2,0.3:0.04:0.5", spec);
    applySizeOption("grading", "1.1", spec);
    SizeSettings settings;
    settings.spec = spec;
    window_->operationSettings()->setSize(settings);
    OperationSettings other;
    other.setFromJson(window_->operationSettings()->toJson());
    QCOMPARE(sizeFieldText(other.size().spec), sizeFieldText(spec));
    QVERIFY(!other.size().spec.empty());
  }

  void refineSizeMeetsTheFieldAndAFailureChangesNothing() {
    openCase3();
    type("attractor curve:2:0.02:0.1:0.5:2");
    type("refine-size aspect-ratio 0 max-cells 0");
    QVERIFY2(transcript().contains("Refine to size: "), qPrintable(transcript()));
    const Domain& domain = window_->document()->domain();
    const auto field = buildSizeField(window_->operationSettings()->size().spec, domain);
    const Mesh& mesh = domain.mesh;
    std::size_t cells = 0;
    for (TriangleId t = 0; t < mesh.triangleSlotCount(); ++t) {
      if (!mesh.isCell(t)) continue;
      ++cells;
      const Triangle& tri = mesh.triangle(t);
      const Point2 a = mesh.point(tri.v[0]), b = mesh.point(tri.v[1]), c = mesh.point(tri.v[2]);
      const double longest = std::max({std::hypot(a.x - b.x, a.y - b.y), std::hypot(b.x - c.x, b.y - c.y),
                                       std::hypot(c.x - a.x, c.y - a.y)});
      const Point2 centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
      QVERIFY2(
          longest <= 1.4 * field->sizeAt(centroid) * (1 + 1e-9),
          qPrintable(QString("cell %1: %2 > 1.4 x %3").arg(t).arg(longest).arg(field->sizeAt(centroid))));
    }
    QVERIFY(cells > 5000);

    // A field that cannot be built (an expression negative somewhere): the error, and the document as it
    // was.
    const int steps = window_->document()->undoStack()->count();
    type("size-expr \"0.1 - x\"");
    type("refine-size");
    QVERIFY2(transcript().contains("refine-size: --size-expr \"0.1 - x\": the size is "),
             qPrintable(transcript()));
    QCOMPARE(window_->document()->undoStack()->count(), steps);
    QCOMPARE(window_->document()->domain().mesh.cellCount(), cells);
  }
};

int main(int argc, char** argv) { return test::runStudioTest<SizeCommandsTest>(argc, argv); }

#include "SizeCommandsTest.moc"
