#pragma once
/// \file EditCommands.h
/// The editing commands of the command language (commands/CommandRegistry.h), each the same call the
/// editing tools make on the EditController: `insert-vertex X Y`, `delete-vertex X Y` (the vertex nearest
/// to X Y), `move-vertex X Y X2 Y2` (the vertex nearest to X Y to X2 Y2), `swap-edge X Y` (the edge nearest
/// to X Y). A refused edit fails with the editor's reason (CommandRefusal::EditRefused); the mesh is
/// unchanged. The editing tools run these commands, so a click is echoed as any command is.

#include "commands/Command.h"
#include "edit/EditResult.h"

namespace harley::ui {

class CommandRegistry;
class EditController;

/// An editor's result as a command's: Ok with its message, or refused (CommandRefusal::EditRefused) with
/// the reason (and, for a change of the domain's shape, how to force it).
CommandResult editCommandResult(const EditResult& result);

void registerEditCommands(CommandRegistry& registry, EditController& controller);

}  // namespace harley::ui
