#pragma once
/// \file ActionBinding.h
/// The binding table of the window's actions and buttons to commands: every QAction of the menus and
/// toolbars, and every button of a panel that runs an operation, carries the name of the command it runs
/// (and its fixed arguments) as properties, and its trigger runs that command through the registry, so the
/// console echoes it and the log keeps its result. tests/ui/ActionBindingTest reads the table: an action
/// without a command fails it.
///
/// Three kinds of entry:
///  * fixed: the action runs `COMMAND ARGS...` (Fit: `fit`; Triangulate MaxMin: `triangulate maxmin`);
///  * toggle: a checkable action runs `COMMAND ARGS... on|off` as it is checked (View > Show edges:
///    `show edges on`);
///  * asks: the action first asks for the rest of the arguments (a file dialog, the selected region, a
///    number) and then runs COMMAND with them; the table names the command only.
/// A control that runs no command (Log's Copy all) says so (kNotACommandProperty) and why.

#include <QString>
#include <QStringList>
#include <functional>

class QAction;
class QAbstractButton;
class QObject;

namespace harley::ui {

/// The properties of the table, on the QAction or the button.
inline constexpr char kCommandProperty[] = "harleyCommand";               ///< QString: the command's name
inline constexpr char kCommandArgumentsProperty[] = "harleyCommandArgs";  ///< QStringList: fixed arguments
inline constexpr char kCommandToggleProperty[] = "harleyCommandToggle";   ///< bool: `on|off` appended
inline constexpr char kCommandAsksProperty[] = "harleyCommandAsks";  ///< bool: the rest is asked for first
inline constexpr char kNotACommandProperty[] = "harleyNotACommand";  ///< QString: why it runs no command

using RunCommand = std::function<void(const QString& name, const QStringList& arguments)>;

/// Enters `trigger` (a QAction or a button) in the table without connecting it: `asks` when its arguments
/// are asked for first.
void nameCommand(QObject* trigger, const QString& name, const QStringList& arguments = {}, bool asks = false);
/// Enters the action and connects its trigger to `run(name, arguments)`.
void bindCommand(QAction* action, const RunCommand& run, const QString& name,
                 const QStringList& arguments = {});
/// The same for a button's click.
void bindCommand(QAbstractButton* button, const RunCommand& run, const QString& name,
                 const QStringList& arguments = {});
/// A checkable action running `name arguments... on` or `... off` when the user checks or unchecks it (not
/// when its state is set to follow the store: QAction::triggered).
void bindToggleCommand(QAction* action, const RunCommand& run, const QString& name,
                       const QStringList& arguments = {});
/// Marks a control that runs no command, with the reason.
void markNotACommand(QObject* control, const QString& why);

/// The command line the entry stands for (`show edges on` for a checked toggle; the name alone for asks).
QString boundCommandLine(const QObject* trigger, bool checked = false);

}  // namespace harley::ui
