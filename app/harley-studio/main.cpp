// harley-studio: the desktop application. Without options it opens the window; with the batch options
// (BatchRun.h) it does what they say on the real window and, with --quit or --commands FILE, exits. An
// interactive session (neither) keeps its window layout, autosaves a changed document and, with no batch
// options, offers the autosave of a session that did not end cleanly (InteractiveSession.h).
#include <QApplication>
#include <QTimer>
#include <cstdio>

#include "BatchRun.h"
#include "InteractiveSession.h"
#include "MainWindow.h"
#include "Usage.h"
#include "common/MemoryTuning.h"
#include "render/VtkRenderWidget.h"

int main(int argc, char** argv) {
  if (const std::optional<int> code = harley::ui::answerVersion(argc, argv)) return *code;
  const bool help = harley::ui::asksForHelp(argc, argv);
  // --help lists the registry's commands: a window that is never shown, needing no display.
  if (help) qputenv("QT_QPA_PLATFORM", "offscreen");
  harley::app::useHugePagesForLargeBlocks(argv);
  harley::ui::VtkRenderWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("HARLEY Studio");
  QApplication::setOrganizationName("HARLEY Studio");
  QApplication::setDesktopFileName("harley-studio");

  if (help) {
    // The offscreen platform's notes (no OpenGL widget there) are not for the reader of --help.
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString&) {});
    harley::ui::MainWindow window;
    std::fputs(harley::ui::usageText(*window.commands()).toLocal8Bit().constData(), stdout);
    return 0;
  }

  harley::ui::BatchRequest request;
  if (const QString error = harley::ui::parseBatchRequest(QApplication::arguments(), request);
      !error.isEmpty()) {
    std::fprintf(stderr, "harley-studio: %s\n", error.toLocal8Bit().constData());
    return 2;
  }
  harley::ui::MainWindow window;
  // A commands file runs to its end (or its quit) and the program exits, as with --quit.
  const bool exits = request.quit || !request.commandsFile.isEmpty();
  window.setBatchMode(exits);
  std::optional<harley::ui::InteractiveSession> session;
  if (!exits) session.emplace(window);
  window.show();
  if (session && !request.any()) session->offerRecovery();
  if (!request.any()) return session->run();

  const int code = harley::ui::runBatch(window, request);  // 2: a flag's value refused
  if (exits || code != 0) return code;
  return session->run();
}
