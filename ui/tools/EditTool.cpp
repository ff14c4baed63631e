#include "tools/EditTool.h"

#include <QLocale>

#include "render/MeshView.h"

namespace harley::ui {

void EditTool::cancel() { view_->setOverlay({}); }

void EditTool::runEdit(const QString& name, std::initializer_list<double> coordinates, bool force) {
  QStringList arguments;
  // The shortest text that reads back as the same double: the command edits exactly where the click was.
  for (double x : coordinates) arguments << QString::number(x, 'g', QLocale::FloatingPointShortest);
  if (force) arguments << QStringLiteral("--force");
  if (runCommand_) runCommand_(name, arguments);
}

}  // namespace harley::ui
