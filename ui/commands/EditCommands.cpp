#include "commands/EditCommands.h"

#include <QObject>

#include "commands/CommandRegistry.h"
#include "model/EditController.h"

namespace harley::ui {

namespace {

CommandParam coordinate(const QString& name) { return CommandParam::real(name, -1e300, 1e300); }

}  // namespace

CommandResult editCommandResult(const EditResult& r) {
  QString message = QString::fromStdString(r.message);
  if (r.refusal == EditRefusal::ChangesDomain)
    message += QObject::tr(" (give --force; with the Delete or Move tool, hold Ctrl)");
  if (!r.ok()) return CommandResult::refused(CommandRefusal::EditRefused, message);
  return CommandResult::ok(message.isEmpty() ? QObject::tr("nothing to change") : message);
}

void registerEditCommands(CommandRegistry& registry, EditController& controller) {
  EditController* c = &controller;
  const auto add = [&registry](const QString& name, std::vector<CommandParam> params, const QString& help,
                               const QString& title, std::function<CommandResult(const CommandArgs&)> run) {
    Command command;
    command.name = name;
    command.params = std::move(params);
    command.help = help;
    command.title = title;
    command.run = std::move(run);
    registry.add(std::move(command));
  };
  add("insert-vertex", {coordinate("X"), coordinate("Y")},
      QObject::tr("Inserts a vertex at X Y (in the model's coordinates); on a boundary segment it becomes a "
                  "curve point."),
      QObject::tr("Insert vertex"), [c](const CommandArgs& a) {
        return editCommandResult(c->insertVertex({a.real("X"), a.real("Y")}));
      });
  add("delete-vertex", {coordinate("X"), coordinate("Y"), CommandParam::flag("--force")},
      QObject::tr("Deletes the vertex nearest to X Y; its cavity is triangulated again. A curve corner (a "
                  "point off the segment joining its curve neighbours) is refused, as deleting it changes "
                  "the domain's shape, unless --force."),
      QObject::tr("Delete vertex"), [c](const CommandArgs& a) {
        return editCommandResult(c->deleteVertexNear({a.real("X"), a.real("Y")}, a.has("--force")));
      });
  add("move-vertex",
      {coordinate("X"), coordinate("Y"), coordinate("X2"), coordinate("Y2"), CommandParam::flag("--force")},
      QObject::tr("Moves the vertex nearest to X Y to X2 Y2 (a boundary vertex slides along its curve). A "
                  "move that changes the domain's shape (a curve corner, or a curve point to a place off "
                  "its straight segment) is refused unless --force."),
      QObject::tr("Move vertex"), [c](const CommandArgs& a) {
        return editCommandResult(
            c->moveVertex({a.real("X"), a.real("Y")}, {a.real("X2"), a.real("Y2")}, a.has("--force")));
      });
  add("swap-edge", {coordinate("X"), coordinate("Y")},
      QObject::tr(
          "Swaps the edge nearest to X Y (not a boundary segment; its quadrilateral must be convex)."),
      QObject::tr("Swap edge"), [c](const CommandArgs& a) {
        return editCommandResult(c->swapEdgeNear({a.real("X"), a.real("Y")}));
      });
}

}  // namespace harley::ui
