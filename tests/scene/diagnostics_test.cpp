// Text-driven diagnostics tests: each diagnostics/NAME.ray compiles to exactly the messages in
// diagnostics/NAME.expected. A new bug becomes a new small input file.
#include "base/files.h"
#include "test_support.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

TEST(Diagnostics, EveryCaseMatchesItsExpectedMessages) {
    fs::path dir = fs::path(RS_TEST_DIR) / "diagnostics";
    int cases = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".ray") continue;
        ++cases;
        auto script = readFile(entry.path().string());
        ASSERT_TRUE(script) << script.error().message;
        fs::path expectedPath = entry.path();
        expectedPath.replace_extension(".expected");
        auto expected = readFile(expectedPath.string());
        ASSERT_TRUE(expected) << "missing " << expectedPath;
        std::string actual = test::diagnostics(*script, entry.path().filename().string());
        EXPECT_EQ(actual, *expected) << "in " << entry.path();
    }
    EXPECT_GE(cases, 3);
}

} // namespace
} // namespace rs
