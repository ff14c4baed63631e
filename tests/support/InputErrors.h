#pragma once
// A check shared by the tests of every reader: a malformed input throws InputError for the right file and
// line, with the message's "FILE:LINE: " prefix and the words that tell the user what is wrong.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "util/Errors.h"

namespace harley::test {

/// Runs `action`, which must throw InputError for `file` at `line` (0: no line, "FILE: ...") with every one
/// of `words` in its message.
inline void expectInputError(const std::function<void()>& action, const std::string& file, std::size_t line,
                             const std::vector<std::string>& words) {
  try {
    action();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file);
    EXPECT_EQ(error.line(), line) << error.what();
    const std::string what = error.what();
    for (const std::string& word : words) EXPECT_NE(what.find(word), std::string::npos) << what;
    const std::string prefix = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  }
}

}  // namespace harley::test
