#pragma once
// `harley-studio --help` and `--version`: answered before any window (or display) is needed.
#include <optional>

namespace harley::ui {

/// When the arguments ask for --help (-h) or --version, prints the answer on standard output and returns
/// the exit code (0); otherwise nullopt.
std::optional<int> answerInfoOptions(int argc, char** argv);

}  // namespace harley::ui
