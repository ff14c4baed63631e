#include "commands/HelpCommands.h"

#include <QFile>
#include <QFileInfo>

#include "MainWindow.h"
#include "commands/CommandRegistry.h"
#include "model/UserGuide.h"
#include "panels/DocumentWindow.h"

namespace harley::ui {

namespace {

// The window's document window named `name`, made when there is none yet.
DocumentWindow* documentWindow(MainWindow& w, const QString& name, const QString& title) {
  auto* d = w.findChild<DocumentWindow*>(name, Qt::FindDirectChildrenOnly);
  if (!d) {
    d = new DocumentWindow(title, &w);
    d->setObjectName(name);
  }
  return d;
}

void present(DocumentWindow* d) {
  d->show();
  d->raise();
  d->activateWindow();
}

}  // namespace

void registerHelpCommands(CommandRegistry& r, MainWindow& w) {
  Command guide;
  guide.name = "user-guide";
  guide.title = QObject::tr("Cannot show the user guide");
  guide.help = QObject::tr("Shows the user guide (the installed user-guide.md) in a window.");
  guide.run = [&w](const CommandArgs&) {
    const QString path = userGuidePath();
    QFile file(path);
    if (path.isEmpty() || !file.open(QIODevice::ReadOnly | QIODevice::Text))
      return CommandResult::failed(QObject::tr("the user guide is not installed (share/doc/harley-studio)"));
    DocumentWindow* d = documentWindow(w, "userGuideWindow", QObject::tr("HARLEY Studio user guide"));
    d->setMarkdown(QString::fromUtf8(file.readAll()), QFileInfo(path).absolutePath());
    present(d);
    return CommandResult::ok(QObject::tr("User guide: %1").arg(path));
  };
  guide.whileBusy = true;
  r.add(std::move(guide));

  Command reference;
  reference.name = "command-reference";
  reference.help = QObject::tr("Shows every command's syntax and help in a window.");
  reference.run = [&w, &r](const CommandArgs&) {
    DocumentWindow* d = documentWindow(w, "commandReferenceWindow", QObject::tr("HARLEY Studio commands"));
    d->setMarkdown(commandReferenceMarkdown(r));
    present(d);
    return CommandResult::ok(QObject::tr("Command reference: %1 commands").arg(r.names().size()));
  };
  reference.whileBusy = true;
  r.add(std::move(reference));
}

}  // namespace harley::ui
