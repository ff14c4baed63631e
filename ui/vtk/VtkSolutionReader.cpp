#include "vtk/VtkSolutionReader.h"

#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cctype>
#include <filesystem>

#include "solution/FlowState.h"
#include "util/Errors.h"

namespace harley::vtkio {

namespace {

// The data set of the file, or null when VTK cannot read it.
vtkSmartPointer<vtkDataSet> readDataSet(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".vtu") {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    if (!reader->CanReadFile(path.c_str())) return nullptr;
    reader->SetFileName(path.c_str());
    reader->Update();
    return vtkSmartPointer<vtkDataSet>(reader->GetOutput());
  }
  auto reader = vtkSmartPointer<vtkGenericDataObjectReader>::New();
  reader->SetFileName(path.c_str());
  reader->ReadAllScalarsOn();
  reader->ReadAllVectorsOn();
  reader->ReadAllFieldsOn();
  if (!reader->OpenVTKFile() || !reader->ReadHeader()) return nullptr;
  reader->CloseVTKFile();
  reader->Update();
  return vtkDataSet::SafeDownCast(reader->GetOutput());
}

vtkDataArray* array(vtkPointData* data, const char* name, int components) {
  vtkDataArray* a = data->GetArray(name);
  return a && a->GetNumberOfComponents() >= components ? a : nullptr;
}

std::string arrayNames(vtkPointData* data) {
  std::string names;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    const char* n = data->GetArrayName(i);
    names += (names.empty() ? "" : ", ") + std::string(n ? n : "(unnamed)");
  }
  return names.empty() ? "none" : names;
}

}  // namespace

PointSolution readVtkSolution(const std::string& path, double gamma) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "cannot open the file");
  const vtkSmartPointer<vtkDataSet> data = readDataSet(path);
  if (!data || data->GetNumberOfPoints() == 0)
    throw InputError(path, 0, "not a VTK file with points (.vtu: XML unstructured grid; .vtk: legacy VTK)");
  vtkPointData* pd = data->GetPointData();
  vtkDataArray *rho = array(pd, "Density", 1), *mom = array(pd, "Momentum", 2), *e = array(pd, "Energy", 1);
  const bool conservative = rho && mom && e;
  if (!conservative) {
    rho = array(pd, "rho", 1);
    mom = array(pd, "U", 2);
    e = array(pd, "p", 1);
    if (!(rho && mom && e))
      throw InputError(path, 0,
                       "the point data have neither Density, Momentum and Energy (SU2) nor rho, U and p "
                       "(foamToVTK); the file's point arrays: " +
                           arrayNames(pd));
  }
  PointSolution out;
  out.fileName = path;
  out.form = conservative ? PointForm::Conservative : PointForm::Primitive;
  const vtkIdType n = data->GetNumberOfPoints();
  out.points.reserve(std::size_t(n));
  out.values.reserve(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    data->GetPoint(i, p);
    out.points.push_back({p[0], p[1]});
    const double r = rho->GetComponent(i, 0), a = mom->GetComponent(i, 0), b = mom->GetComponent(i, 1);
    const double last = e->GetComponent(i, 0);
    out.values.push_back(conservative ? Conserved{r, a, b, last}
                                      : conservedFromPrimitive(r, a, b, last, gamma));
  }
  return out;
}

}  // namespace harley::vtkio
