#include "vtk/VtuWriter.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "util/Errors.h"
#include "vtk/MeshToVtk.h"

namespace harley::vtkio {

void writeVtu(const std::string& path, const Mesh& mesh) {
  // VTK's writer wants a file name; reserve a unique temporary one beside the target so the final rename is
  // atomic (same file system), and let the writer overwrite it.
  std::string temp = path + ".tmpXXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  ::close(fd);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(temp.c_str());
  writer->SetInputData(meshToUnstructuredGrid(mesh));
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  const int ok = writer->Write();
  if (ok != 1 || writer->GetErrorCode() != 0) {
    std::remove(temp.c_str());
    throw OutputError("cannot write " + path + ": the VTK writer failed");
  }
  ::chmod(temp.c_str(), 0644);
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw OutputError("cannot write " + path + ": " + reason);
  }
}

}  // namespace harley::vtkio
