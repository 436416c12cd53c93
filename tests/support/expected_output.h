// Committed expected output: compares what a test produced with the file beside its input and
// shows the difference as a unified line diff, or, with RS_UPDATE_EXPECTED=1 in the
// environment (tools/update-expected sets it), writes the file instead, so that expectations
// change only on purpose and the change is reviewed as a git diff.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace rs::test {

// True when RS_UPDATE_EXPECTED=1: tests write their expected files instead of checking them.
bool updatingExpectations();

// A unified diff (`--- expected`, `+++ actual`, `@@` hunks with three lines of context) of two
// texts, line by line; empty when they are equal. Very long diffs are cut, saying so.
std::string unifiedDiff(std::string_view expected, std::string_view actual,
                        const std::string& expectedName = "expected",
                        const std::string& actualName = "actual");

// Checks `actual` against the file `expected`: a test failure naming the file, with the diff,
// when they differ or the file is missing. In update mode the file is written (only when its
// text changes) and nothing fails.
void expectMatchesFile(const std::filesystem::path& expected, const std::string& actual);

} // namespace rs::test
