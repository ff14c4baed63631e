#pragma once
// `harley-studio --help` and `--version`. --version is answered before any window; --help lists the batch
// flags and every command of the registry, so it is made from a window that is never shown (on Qt's
// offscreen platform: no display needed).
#include <QString>
#include <optional>

namespace harley::ui {

class CommandRegistry;

/// When the arguments ask for --version, prints it and returns 0; otherwise nullopt.
std::optional<int> answerVersion(int argc, char** argv);
/// Whether the arguments ask for --help (-h).
bool asksForHelp(int argc, char** argv);
/// The whole --help text: the program's options, then the batch flags and the commands (BatchRun.h).
QString usageText(const CommandRegistry& registry);

}  // namespace harley::ui
