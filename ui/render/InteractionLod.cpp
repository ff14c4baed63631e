#include "render/InteractionLod.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <chrono>

namespace harley::ui {

InteractionLod::InteractionLod(vtkRenderer* renderer) {
  mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper_->ScalarVisibilityOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper_);
  actor_->VisibilityOff();
  actor_->PickableOff();
  renderer->AddActor(actor_);
}

InteractionLod::~InteractionLod() = default;

vtkPolyData* InteractionLod::data() const { return data_; }
vtkActor* InteractionLod::actor() const { return actor_; }
vtkPolyDataMapper* InteractionLod::mapper() const { return mapper_; }

void InteractionLod::setTargetCells(long long cells) {
  targetCells_ = cells;
  source_ = nullptr;
  sourceTime_ = 0;
}

void InteractionLod::adopt(vtkPolyData* copy, const ClusterGrid& grid, vtkPolyData* source, double seconds) {
  data_ = copy;
  grid_ = grid;
  source_ = source;
  sourceTime_ = source->GetMTime();
  lastBuildSeconds_ = seconds;
  ++builds_;
  mapper_->SetInputData(data_);
}

bool InteractionLod::update(bool moving, vtkActor* meshActor, vtkPolyDataMapper* meshMapper,
                            vtkPolyData* source) {
  const bool use = moving && meshActor && meshMapper && source && source->GetNumberOfPolys() > minCells_;
  if (use) {
    if (source != source_ || source->GetMTime() != sourceTime_ || !data_) {
      const auto start = std::chrono::steady_clock::now();
      data_ = clusterToTarget(source, targetCells_, &grid_);
      lastBuildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++builds_;
      source_ = source;
      sourceTime_ = source->GetMTime();
      mapper_->SetInputData(data_);
    }
    mirror(meshActor, meshMapper);
  }
  actor_->SetVisibility(use);
  if (meshActor) meshActor->SetVisibility(!use);
  shown_ = use;
  return use;
}

void InteractionLod::mirror(vtkActor* meshActor, vtkPolyDataMapper* meshMapper) {
  // Setting what is already set changes nothing (VTK's setters compare), so the copy's buffers are
  // uploaded again only when the colouring really changed.
  // Not vtkMapper::ShallowCopy: the override that runs (vtkOpenGLPolyDataMapper's, through
  // vtkPolyDataMapper's) also takes the mesh mapper's input connection, so the copy would draw the full mesh;
  // and vtkMapper's own part asks the mesh mapper for GetLookupTable unconditionally (see below).
  // vtkMapper::GetLookupTable makes a default table (and so modifies the mesh mapper, whose buffers would
  // then be built again) when there is none: ask for it only when the mesh is coloured, when it has one.
  if (meshMapper->GetScalarVisibility()) mapper_->SetLookupTable(meshMapper->GetLookupTable());
  mapper_->SetScalarVisibility(meshMapper->GetScalarVisibility());
  mapper_->SetScalarMode(meshMapper->GetScalarMode());
  mapper_->SetColorMode(meshMapper->GetColorMode());
  mapper_->SetScalarRange(meshMapper->GetScalarRange());
  mapper_->SetUseLookupTableScalarRange(meshMapper->GetUseLookupTableScalarRange());
  mapper_->SetInterpolateScalarsBeforeMapping(meshMapper->GetInterpolateScalarsBeforeMapping());
  mapper_->SetArrayAccessMode(meshMapper->GetArrayAccessMode());
  mapper_->SetArrayName(meshMapper->GetArrayName());
  mapper_->SetArrayId(meshMapper->GetArrayId());
  mapper_->SetArrayComponent(meshMapper->GetArrayComponent());
  vtkProperty* from = meshActor->GetProperty();
  vtkProperty* to = actor_->GetProperty();
  to->SetColor(from->GetColor());
  to->SetAmbient(from->GetAmbient());
  to->SetDiffuse(from->GetDiffuse());
  to->SetSpecular(from->GetSpecular());
  to->SetOpacity(from->GetOpacity());
  to->EdgeVisibilityOff();
}

}  // namespace harley::ui
