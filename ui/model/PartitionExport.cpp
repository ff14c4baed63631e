#include "model/PartitionExport.h"

#include <QObject>
#include <stdexcept>

#include "model/PartitionState.h"
#include "partition/CommunicationGraph.h"
#include "util/Errors.h"
#include "vtk/PvtuWriter.h"

namespace harley::ui {

QString writePartitionFile(const DocumentView& snapshot, PartitionFile kind, const QString& path) {
  if (!snapshot.mesh || !snapshot.partition)
    return QObject::tr("There is no partition to export: partition the mesh first (Partition panel).");
  const PartitionState& p = *snapshot.partition;
  const std::string name = path.toStdString();
  try {
    switch (kind) {
      case PartitionFile::Parts:
        writePartFile(name, p.result.part);
        break;
      case PartitionFile::Schedule:
        writeScheduleFile(name, p.communication);
        break;
      case PartitionFile::Vtu:
      case PartitionFile::Pvtu: {
        // The solution in grid point order, when the mesh has one (a domain's grid: meshVertexOfGridPoint).
        std::vector<Conserved> values;
        if (snapshot.solution && !p.meshVertexOfGridPoint.empty())
          for (const VertexId v : p.meshVertexOfGridPoint)
            if (v < snapshot.solution->values.size()) values.push_back(snapshot.solution->values[v]);
        if (values.size() != p.grid.points.size()) values.clear();
        vtkio::PartitionedGrid grid;
        grid.grid = &p.grid;
        grid.part = p.result.part;
        grid.partCount = p.result.partCount;
        grid.values = values;
        if (snapshot.solution) grid.gamma = snapshot.solution->gamma;
        if (kind == PartitionFile::Vtu)
          vtkio::writePartitionedVtu(name, grid);
        else
          vtkio::writePvtu(name, grid);
        break;
      }
    }
  } catch (const OutputError& e) {
    return QString::fromStdString(e.what());
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(name + ": " + e.what());
  }
  return {};
}

}  // namespace harley::ui
