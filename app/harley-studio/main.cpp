// harley-studio: the desktop application. Without options it opens the window; with the batch options
// (BatchRun.h) it does what they say on the real window and, with --quit, exits.
#include <QApplication>
#include <QTimer>
#include <cstdio>

#include "BatchRun.h"
#include "MainWindow.h"
#include "common/MemoryTuning.h"
#include "render/VtkRenderWidget.h"

int main(int argc, char** argv) {
  harley::app::useHugePagesForLargeBlocks(argv);
  harley::ui::VtkRenderWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("HARLEY Studio");
  QApplication::setOrganizationName("HARLEY Studio");

  harley::ui::BatchRequest request;
  if (const QString error = harley::ui::parseBatchRequest(QApplication::arguments(), request);
      !error.isEmpty()) {
    std::fprintf(stderr, "harley-studio: %s\n", error.toLocal8Bit().constData());
    return 2;
  }
  harley::ui::MainWindow window;
  window.setBatchMode(request.quit);
  window.show();
  if (!request.any()) return QApplication::exec();

  const int code = harley::ui::runBatch(window, request);
  if (request.quit || code != 0) return code;
  return QApplication::exec();
}
