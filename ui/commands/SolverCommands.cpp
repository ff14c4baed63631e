#include "commands/SolverCommands.h"

#include <QFileInfo>
#include <memory>
#include <optional>
#include <stdexcept>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "commands/StudioCommands.h"
#include "domain/CurveValidation.h"
#include "model/AirfoilImport.h"
#include "pipeline/FarFieldText.h"
#include "pipeline/GridOutput.h"
#include "util/Errors.h"

namespace harley::ui {

namespace {

using P = CommandParam;

QString tr(const char* text) { return QObject::tr(text); }

// far-field's one argument, as its syntax shows it.
const QString kFarFieldSpec = QStringLiteral("circle:R:N|rect:XMIN,YMIN,XMAX,YMAX:N");

// The far field import-airfoil builds, and the files it imported last (far-field imports them again into
// the document they made, while it is unchanged).
struct AirfoilSession {
  std::optional<pipeline::FarField> farField;
  QStringList files;
  quint64 revision = 0;  ///< the document's revision right after the import
};

CommandResult importInto(MainWindow& w, AirfoilSession& session, const QStringList& files) {
  AirfoilImport made;
  try {
    made = importAirfoils(files, *session.farField);
  } catch (const InputError& e) {  // CurveError included: the element's file, line and point
    return CommandResult::failed(QString::fromStdString(e.what()));
  } catch (const ImpossibleRequest& e) {
    return CommandResult::failed(files.first() + ": " + QString::fromStdString(e.what()));
  }
  const std::size_t curves = made.input.curves.size();
  w.document()->replaceInput(std::move(made.input), files.first(), std::move(made.markers));
  session.files = files;
  session.revision = w.document()->revision();
  made.report << tr("Imported %1 airfoil element(s) in the far field %2: %3 curves")
                     .arg(files.size())
                     .arg(QString::fromStdString(pipeline::farFieldText(*session.farField)))
                     .arg(curves);
  return CommandResult::ok(made.report.join('\n'));
}

void addAirfoilImport(CommandRegistry& r, MainWindow& w) {
  auto session = std::make_shared<AirfoilSession>();
  Command farField;
  farField.name = "far-field";
  farField.title = tr("Cannot make the far field");
  farField.params = {P::file(kFarFieldSpec)};
  farField.help =
      tr("Sets the far field import-airfoil puts round the elements, as harley --far-field: a circle of N "
         "points, radius R chords, or a rectangle XMIN..XMAX by YMIN..YMAX chords with N points a side, "
         "about the centre of the first element's bounding box. Run after import-airfoil, it imports the "
         "same files again in the new far field (while the document is as the import made it).");
  farField.run = [&w, session](const CommandArgs& a) {
    try {
      session->farField = pipeline::parseFarField(a.text(kFarFieldSpec).toStdString(), "far-field");
    } catch (const std::invalid_argument& e) {
      return CommandResult::failed(QString::fromStdString(e.what()));
    }
    if (!session->files.isEmpty() && w.document()->revision() == session->revision)
      return importInto(w, *session, session->files);
    return CommandResult::ok(tr("The far field of the next import-airfoil: %1")
                                 .arg(QString::fromStdString(pipeline::farFieldText(*session->farField))));
  };
  r.add(std::move(farField));

  Command import;
  import.name = "import-airfoil";
  import.title = tr("Cannot import the airfoil");
  import.params = {P::flag("--discard"), P::file().many()};
  import.help =
      tr("Imports airfoil coordinate files (Selig or Lednicer, one element each, in order) in the far field "
         "far-field set, as harley -i A.dat [-i B.dat ...] --far-field reads them: one curve per element, "
         "named airfoil (one element) or element_1, element_2, ... (walls), the far field last (farfield). "
         "Unexported changes are kept or asked about as open does.");
  import.run = [&w, session ](const CommandArgs& a) {
    if (!session->farField) return CommandResult::failed(
        tr("airfoil elements need a far field: run far-field circle:R:N or rect:XMIN,YMIN,XMAX,YMAX:N "
           "first"));
  if (CommandResult kept = mayReplace(w, a); kept.failedNow()) return kept;
  return importInto(w, *session, a.words("FILE"));
};
r.add(std::move(import));
}  // namespace

void addMarker(CommandRegistry& r, MainWindow& w) {
  Command marker;
  marker.name = "marker";
  marker.title = tr("Cannot name the curve");
  marker.params = {P::integer("K", 1, 1e9), P::file("NAME"), P::file("KIND").orNot()};
  marker.help = tr(
      "Names curve K (from 1, the input's order) for the solver exports, as harley --marker K:NAME[:KIND]: "
      "NAME without spaces or quotes, KIND wall, farfield, inlet, outlet, symmetry or any other word "
      "(default: other). One undo step; the marker stays with the curve through every operation.");
  marker.run = [&w](const CommandArgs& a) {
    Document& d = *w.document();
    const std::size_t curves = d.markedCurveCount();
    const auto k = static_cast<std::size_t>(a.integer("K"));
    const QString name = a.text("NAME");
    if (k > curves)
      return CommandResult::failed(
          tr("there is no curve %1 to name %2: the document has %3 curve(s)").arg(k).arg(name).arg(curves));
    if (const auto problem = markerNameProblem(name.toStdString()))
      return CommandResult::failed(tr("curve %1: %2").arg(k).arg(QString::fromStdString(*problem)));
    Marker m;
    m.name = name.toStdString();
    if (a.has("KIND")) {
      m.kind = markerKindOf(a.text("KIND").toStdString());
      if (m.kind == MarkerKind::Other) m.kindText = a.text("KIND").toStdString();
    }
    d.setMarker(k - 1, m, tr("Marker of curve %1").arg(k));
    const QString kindText = m.kindText.empty() && m.kind == MarkerKind::Other
                                 ? tr("other")
                                 : QString::fromStdString(markerKindName(m));
    return CommandResult::ok(tr("Curve %1 is %2 (%3)").arg(k).arg(name).arg(kindText));
  };
  r.add(std::move(marker));
}

// A solver export: the registry's format for the kind, and a warning when curves keep default names.
Command solverExport(MainWindow& w, const char* name, ExportKind kind, const QString& help,
                     const QString& what = QStringLiteral("FILE")) {
  Command c;
  c.name = name;
  c.title = tr("Cannot write the file");
  c.params = {P::file(what)};
  c.help = help;
  c.run = [&w, kind, what](const CommandArgs& a) {
    QString path = a.text(what);
    if (kind == ExportKind::Foam) path = polyMeshFolder(path);
    const ExportKind written =
        kind == ExportKind::Msh41 && a.text("--msh-version") == "2.2" ? ExportKind::Msh22 : kind;
    const QString warning = w.document()->hasMesh()
                                ? defaultNamesWarning(pipeline::gridOf(w.document()->domain()).markers)
                                : QString();
    return startWindowJob(
        w, tr("Export"), [&w, written, &path] { return w.startExport(written, path); },
        [path, warning](const JobEnd&) {
          return CommandResult::ok(tr("Wrote %1").arg(path) + (warning.isEmpty() ? "" : "\n" + warning));
        });
  };
  return c;
}

void addSolverExports(CommandRegistry& r, MainWindow& w) {
  r.add(solverExport(
      w, "export-su2", ExportKind::Su2,
      tr("Writes the mesh as an SU2 .su2 file, one MARKER_TAG per curve (as harley -o FILE.su2).")));
  Command msh = solverExport(
      w, "export-msh", ExportKind::Msh41,
      tr("Writes the mesh as a Gmsh .msh file, MSH 4.1 or, with --msh-version 2.2, the legacy one; one "
         "physical group per marker (as harley -o FILE.msh)."));
  msh.params.push_back(P::choice("VERSION", {"4.1", "2.2"}).after("--msh-version"));
  r.add(std::move(msh));
  r.add(solverExport(w, "export-cgns", ExportKind::Cgns,
                     tr("Writes the mesh as a CGNS file (a BAR_2 section and a ZoneBC entry per marker; the "
                        "solution when there is one), as harley -o FILE.cgns.")));
  r.add(
      solverExport(w, "export-foam", ExportKind::Foam,
                   tr("Writes the mesh as a one-cell-thick OpenFOAM polyMesh into DIR/constant/polyMesh (DIR "
                      "itself when it ends so), one patch per marker typed by its kind (as harley -o "
                      "DIR/constant/polyMesh)."),
                   QStringLiteral("DIR")));
  r.add(
      solverExport(w, "export-medit", ExportKind::Medit,
                   tr("Writes the mesh as a Medit .mesh file (edge references = curve numbers; a .sol beside "
                      "it with the solution when there is one), as harley -o FILE.mesh.")));
  r.add(solverExport(w, "export-triangle", ExportKind::Triangle,
                     tr("Writes the mesh as Triangle's .node, .ele and .poly (boundary markers = curve "
                        "numbers), as harley -o FILE.node.")));
}

}  // namespace harley::ui

std::vector<std::size_t> defaultNamedCurves(const std::vector<Marker>& markers) {
  std::vector<std::size_t> curves;
  for (std::size_t k = 0; k < markers.size(); ++k)
    if (hasDefaultName(markers[k], k)) curves.push_back(k + 1);
  return curves;
}

QString defaultNamesWarning(const std::vector<Marker>& markers) {
  const std::vector<std::size_t> curves = defaultNamedCurves(markers);
  if (curves.empty()) return {};
  QStringList numbers, names;
  for (std::size_t k : curves) {
    numbers << QString::number(k);
    names << QString::fromStdString(markers[k - 1].name);
  }
  return tr("warning: curve(s) %1 still have the default name(s) %2: a solver cannot tell them apart; name "
            "them with marker K NAME [KIND]")
      .arg(numbers.join(", "), names.join(", "));
}

QString polyMeshFolder(const QString& dir) {
  QString d = dir;
  while (d.size() > 1 && d.endsWith('/')) d.chop(1);
  if (d.endsWith(QLatin1String("constant/polyMesh"))) return d;
  return d + QStringLiteral("/constant/polyMesh");
}

void registerSolverCommands(CommandRegistry& registry, MainWindow& window) {
  addMarker(registry, window);
  addAirfoilImport(registry, window);
  addSolverExports(registry, window);
}

}  // namespace harley::ui
