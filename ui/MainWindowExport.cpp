// The main window's exports (MainWindow.h: planExport, exportNow, startExport): each kind of file is
// planned from the document on the GUI thread, then written at once or in a job.
#include <QFileInfo>
#include <optional>

#include "MainWindow.h"
#include "io/SolutionFile.h"
#include "model/DeferredCopy.h"
#include "model/Fields.h"
#include "model/OperationSettings.h"
#include "model/PartitionExport.h"
#include "panels/JobProgress.h"
#include "pipeline/GridOutput.h"
#include "solution/Adaptation.h"
#include "util/Errors.h"
#include "vtk/VtkFormats.h"

namespace harley::ui {

namespace {

ExportPlan nothing(const QString& why) {
  ExportPlan plan;
  plan.error = why;
  return plan;
}

// The partition's files, written by writePartitionFile (which returns its error).
ExportPlan partitionPlan(const std::shared_ptr<DeferredCopy>& copy, PartitionFile kind, const QString& path) {
  ExportPlan plan;
  plan.write = [copy, kind, path](ProgressObserver* observer) {
    if (observer) {
      observer->progress("Writing", 0, 0);
      if (observer->cancelRequested()) throw OperationCancelled();
    }
    if (const QString error = writePartitionFile(copy->get().view(), kind, path); !error.isEmpty())
      throw OutputError(error.toStdString());
  };
  return plan;
}

// A mesh file in one of the registry's formats: the grid numbering made only for a format that needs it,
// the solution (and the measure per cell) given to a format that carries it.
// The grid, its markers and its points' mesh vertices are gridOf's, as `harley -o` writes them, so the
// files are the same byte for byte.
ExportPlan meshPlan(const std::shared_ptr<DeferredCopy>& copy, const pipeline::MeshFormat* format,
                    const std::string& file, const std::optional<SolutionMeasureChoice>& measure,
                    MshVersion mshVersion = MshVersion::V41) {
  if (!format)
    return nothing(QObject::tr("No format writes %1 in this build.").arg(QString::fromStdString(file)));
  ExportPlan plan;
  plan.marksSaved = format->opensAsDocument();  // only a file that opens again as this document saves it
  plan.write = [copy, format, file, measure, mshVersion](ProgressObserver* observer) {
    if (observer) observer->progress("Preparing the file", 0, 0);
    const DocumentCopy& c = copy->get();
    const DocumentView m = c.view();
    pipeline::GridOutcome made;
    if (format->needsGrid()) made = pipeline::gridOf(c.domain);
    const Grid& grid = made.grid;
    std::vector<double> cellMeasure;
    pipeline::SolutionData solution;
    if (m.solution && measure) {
      cellMeasure = solutionCellMeasures(*m.mesh, m.solution->values, *measure);
      solution = {m.solution->values, m.solution->gamma, cellMeasure, solutionMeasureTitle(measure->ival)};
    }
    if (observer && observer->cancelRequested()) throw OperationCancelled();
    pipeline::MeshOutput output;
    output.mesh = m.mesh;
    output.grid = &grid;
    output.solution = m.solution && measure ? &solution : nullptr;
    output.observer = observer;
    output.markers = made.markers;
    output.meshVertexOfGridPoint = made.meshVertexOfGridPoint;
    output.mshVersion = mshVersion;
    format->write(file, output);
  };
  return plan;
}

}  // namespace

std::string solverFormatExtension(ExportKind kind) {
  switch (kind) {
    case ExportKind::Su2:
      return ".su2";
    case ExportKind::Msh41:
    case ExportKind::Msh22:
      return ".msh";
    case ExportKind::Cgns:
      return ".cgns";
    case ExportKind::Foam:
      return "constant/polyMesh";
    case ExportKind::Medit:
      return ".mesh";
    case ExportKind::Triangle:
      return ".node";
    default:
      return "";
  }
}

const pipeline::MeshFormatRegistry& meshFormats() {
  static const pipeline::MeshFormatRegistry formats = vtkio::allMeshFormats();
  return formats;
}

ExportPlan MainWindow::planExport(ExportKind kind, const QString& path) {
  if (!document_.hasMesh()) return nothing(tr("There is no mesh to export."));
  // The writer's own copy of the document as it is now, made by the writer: the document may move on while
  // it writes. The checks below read the document itself.
  const auto copy = document_.deferredCopy();
  const DocumentView m = document_.view();
  const std::string file = path.toStdString();
  ExportPlan plan;
  switch (kind) {
    case ExportKind::Grid:
      return meshPlan(copy, meshFormats().withExtension(".grid"), file, {});
    case ExportKind::Solution:
      if (!m.solution) return nothing(tr("There is no solution to export."));
      if (m.curves.empty())
        return nothing(tr("A solution is exported with a domain's grid; this mesh has no curves."));
      plan.write = [copy, file](ProgressObserver* observer) {
        if (observer) observer->progress("Writing the solution", 0, 0);
        // The grid order export-grid writes: gridOf says which mesh vertex each grid point is.
        const DocumentCopy& c = copy->get();
        const SolutionState& s = *c.state.solution;
        const Solution solution =
            solutionForGrid(s.header, s.values, pipeline::gridOf(c.domain).meshVertexOfGridPoint);
        if (observer && observer->cancelRequested()) throw OperationCancelled();
        writeSolutionFile(file, solution, s.header.encoding);
      };
      return plan;
    case ExportKind::Vtu: {
      // With a solution, the adapt settings' measure (chosen now) goes with it as cell data.
      SolutionMeasureChoice measure = settings_->adapt().measureChoice();
      if (m.solution) measure.gamma = m.solution->gamma;
      return meshPlan(copy, meshFormats().withExtension(".vtu"), file, measure);
    }
    case ExportKind::ByName: {
      SolutionMeasureChoice measure = settings_->adapt().measureChoice();
      if (m.solution) measure.gamma = m.solution->gamma;
      return meshPlan(copy, &meshFormats().forPath(file), file, measure);
    }
    case ExportKind::Su2:
    case ExportKind::Msh41:
    case ExportKind::Msh22:
    case ExportKind::Cgns:
    case ExportKind::Foam:
    case ExportKind::Medit:
    case ExportKind::Triangle: {
      SolutionMeasureChoice measure = settings_->adapt().measureChoice();
      if (m.solution) measure.gamma = m.solution->gamma;
      const MshVersion version = kind == ExportKind::Msh22 ? MshVersion::V22 : MshVersion::V41;
      return meshPlan(copy, meshFormats().withExtension(solverFormatExtension(kind)), file, measure, version);
    }
    case ExportKind::PartFile:
      return partitionPlan(copy, PartitionFile::Parts, path);
    case ExportKind::Schedule:
      return partitionPlan(copy, PartitionFile::Schedule, path);
    case ExportKind::PartitionedVtu:
      return partitionPlan(copy, PartitionFile::Vtu, path);
    case ExportKind::Pvtu:
      return partitionPlan(copy, PartitionFile::Pvtu, path);
  }
  return nothing(tr("unknown export"));
}

QString MainWindow::exportNow(ExportKind kind, const QString& path) {
  const ExportPlan plan = planExport(kind, path);
  if (!plan.error.isEmpty()) return plan.error;
  try {
    plan.write(nullptr);
  } catch (const OutputError& e) {
    return QString::fromStdString(e.what());
  } catch (const GeometryError& e) {
    return QString::fromStdString(e.what());
  }
  if (plan.marksSaved) {
    document_.markSaved();
    updateTitle();
  }
  return {};
}

bool MainWindow::startExport(ExportKind kind, const QString& path) {
  if (job_->isRunning()) return false;
  const ExportPlan plan = planExport(kind, path);
  if (!plan.error.isEmpty()) return refuse(tr("Cannot write the file"), plan.error);
  const QString title = tr("Export %1").arg(QFileInfo(path).fileName());
  return runJob<ExportOutcome>(
      title, exportProgress_,
      [write = plan.write, path](ProgressObserver& observer) {
        try {
          write(&observer);
        } catch (const GeometryError& e) {
          throw OutputError(e.what());  // a mesh the grid cannot hold is the file's failure
        }
        return ExportOutcome{path};
      },
      [this, marksSaved = plan.marksSaved](ExportOutcome& outcome) {
        if (marksSaved) {
          document_.markSaved();
          updateTitle();
        }
        inform(tr("Wrote %1").arg(outcome.path));
      });
}

QString MainWindow::exportGrid(const QString& path) { return exportNow(ExportKind::Grid, path); }
QString MainWindow::exportSolution(const QString& path) { return exportNow(ExportKind::Solution, path); }
QString MainWindow::exportVtu(const QString& path) { return exportNow(ExportKind::Vtu, path); }
QString MainWindow::exportPartFile(const QString& path) { return exportNow(ExportKind::PartFile, path); }
QString MainWindow::exportSchedule(const QString& path) { return exportNow(ExportKind::Schedule, path); }
QString MainWindow::exportPartitionedVtu(const QString& path) {
  return exportNow(ExportKind::PartitionedVtu, path);
}
QString MainWindow::exportPvtu(const QString& path) { return exportNow(ExportKind::Pvtu, path); }

}  // namespace harley::ui
