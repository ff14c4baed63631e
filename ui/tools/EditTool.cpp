#include "tools/EditTool.h"

#include "render/MeshView.h"

namespace harley::ui {

void EditTool::cancel() { view_->setOverlay({}); }

}  // namespace harley::ui
