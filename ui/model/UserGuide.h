#pragma once
/// \file UserGuide.h
/// Where the user guide is: docs/user-guide.md as installed (datadir/doc/harley-studio, beside the
/// programs' bindir, with its images/ folder), or, for a program run from the build tree, the source
/// tree's; and the command reference, made from the registry's commands so it cannot drift from them.

#include <QString>

namespace harley::ui {

class CommandRegistry;

/// The user guide's path, or an empty string when neither the installed nor the source tree's is there.
QString userGuidePath();

/// Every command of `registry`, in alphabetical order: its syntax and help, as Markdown.
QString commandReferenceMarkdown(const CommandRegistry& registry);

}  // namespace harley::ui
