// The main window's exports (MainWindow.h: planExport, exportNow, startExport): each kind of file is
// planned from the document on the GUI thread, then written at once or in a job.
#include <QFileInfo>

#include "MainWindow.h"
#include "io/GridFile.h"
#include "io/SolutionFile.h"
#include "mesh/GridConversion.h"
#include "model/Fields.h"
#include "model/OperationSettings.h"
#include "model/PartitionExport.h"
#include "panels/JobProgress.h"
#include "solution/Adaptation.h"
#include "util/Errors.h"
#include "vtk/VtuWriter.h"

namespace harley::ui {

namespace {

ExportPlan nothing(const QString& why) {
  ExportPlan plan;
  plan.error = why;
  return plan;
}

// The partition's files, written by writePartitionFile (which returns its error).
ExportPlan partitionPlan(const MeshSnapshot& m, PartitionFile kind, const QString& path) {
  ExportPlan plan;
  plan.write = [m, kind, path](ProgressObserver* observer) {
    if (observer) {
      observer->progress("Writing", 0, 0);
      if (observer->cancelRequested()) throw OperationCancelled();
    }
    if (const QString error = writePartitionFile(m, kind, path); !error.isEmpty())
      throw OutputError(error.toStdString());
  };
  return plan;
}

}  // namespace

ExportPlan MainWindow::planExport(ExportKind kind, const QString& path) {
  if (!document_.hasMesh()) return nothing(tr("There is no mesh to export."));
  // The snapshot is shared: the writer reads it while the document may move on (edits wait for the job).
  const MeshSnapshot m = document_.mesh();
  const std::string file = path.toStdString();
  ExportPlan plan;
  switch (kind) {
    case ExportKind::Grid:
      plan.marksSaved = true;  // the only file that opens again as this document
      plan.write = [m, file](ProgressObserver* observer) {
        if (observer) observer->progress("Writing the grid", 0, 0);
        const Grid grid = m.curves.empty() ? gridFromMesh(*m.mesh) : gridFromDomain(*m.mesh, m.curves);
        if (observer && observer->cancelRequested()) throw OperationCancelled();
        writeGridFile(file, grid);
      };
      return plan;
    case ExportKind::Solution:
      if (!m.solution) return nothing(tr("There is no solution to export."));
      if (m.curves.empty())
        return nothing(tr("A solution is exported with a domain's grid; this mesh has no curves."));
      plan.write = [m, file](ProgressObserver* observer) {
        if (observer) observer->progress("Writing the solution", 0, 0);
        // The grid order export-grid writes: gridFromDomain says which mesh vertex each grid point is.
        std::vector<VertexId> meshVertexOfGridPoint;
        (void)gridFromDomain(*m.mesh, m.curves, &meshVertexOfGridPoint);
        const Solution solution =
            solutionForGrid(m.solution->header, m.solution->values, meshVertexOfGridPoint);
        if (observer && observer->cancelRequested()) throw OperationCancelled();
        writeSolutionFile(file, solution, m.solution->header.encoding);
      };
      return plan;
    case ExportKind::Vtu: {
      if (!m.solution) {
        plan.write = [m, file](ProgressObserver* observer) { vtkio::writeVtu(file, *m.mesh, observer); };
        return plan;
      }
      // The flow variables as point data, and the adapt settings' measure (chosen now) as cell data.
      SolutionMeasureChoice measure = settings_->adapt().measureChoice();
      measure.gamma = m.solution->gamma;
      plan.write = [m, file, measure](ProgressObserver* observer) {
        if (observer) observer->progress("Measuring the cells", 0, 0);
        const std::vector<double> cellMeasure = solutionCellMeasures(*m.mesh, m.solution->values, measure);
        const vtkio::VtuSolution solution{m.solution->values, m.solution->gamma, cellMeasure,
                                          solutionMeasureTitle(measure.ival)};
        vtkio::writeVtu(file, *m.mesh, solution, observer);
      };
      return plan;
    }
    case ExportKind::PartFile:
      return partitionPlan(m, PartitionFile::Parts, path);
    case ExportKind::Schedule:
      return partitionPlan(m, PartitionFile::Schedule, path);
    case ExportKind::PartitionedVtu:
      return partitionPlan(m, PartitionFile::Vtu, path);
    case ExportKind::Pvtu:
      return partitionPlan(m, PartitionFile::Pvtu, path);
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
