// The diff the text-driven tests print on failure: a reader has to be able to trust it.
#include "expected_output.h"

#include <gtest/gtest.h>

namespace rs::test {
namespace {

TEST(UnifiedDiff, EqualTextsHaveNoDiff) {
    EXPECT_EQ(unifiedDiff("a\nb\n", "a\nb\n"), "");
    EXPECT_EQ(unifiedDiff("", ""), "");
}

TEST(UnifiedDiff, OneChangedLineWithItsContext) {
    std::string expected = "1\n2\n3\n4\n5\n6\n7\n8\n9\n";
    std::string actual = "1\n2\n3\n4\nfive\n6\n7\n8\n9\n";
    EXPECT_EQ(unifiedDiff(expected, actual, "e", "a"),
              "--- e\n+++ a\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+five\n 6\n 7\n 8\n");
}

TEST(UnifiedDiff, DistantChangesAreSeparateHunksNearOnesOne) {
    std::string a, b;
    for (int i = 1; i <= 20; ++i) {
        a += std::to_string(i) + "\n";
        b += (i == 2 || i == 18 ? "x" : std::to_string(i)) + "\n";
    }
    EXPECT_EQ(unifiedDiff(a, b, "e", "a"), "--- e\n+++ a\n"
                                           "@@ -1,5 +1,5 @@\n 1\n-2\n+x\n 3\n 4\n 5\n"
                                           "@@ -15,6 +15,6 @@\n 15\n 16\n 17\n-18\n+x\n 19\n 20\n");
    std::string c = "1\n2\n3\n4\n5\n", d = "1\nx\n3\n4\ny\n";
    EXPECT_EQ(unifiedDiff(c, d, "e", "a"),
              "--- e\n+++ a\n@@ -1,5 +1,5 @@\n 1\n-2\n+x\n 3\n 4\n-5\n+y\n");
}

TEST(UnifiedDiff, AddedAndRemovedLinesAndAMissingNewline) {
    EXPECT_EQ(unifiedDiff("a\nb\n", "a\nb\nc\n", "e", "a"),
              "--- e\n+++ a\n@@ -1,2 +1,3 @@\n a\n b\n+c\n");
    EXPECT_EQ(unifiedDiff("a\nb\nc\n", "b\nc\n", "e", "a"),
              "--- e\n+++ a\n@@ -1,3 +1,2 @@\n-a\n b\n c\n");
    EXPECT_EQ(unifiedDiff("", "a\n", "e", "a"), "--- e\n+++ a\n@@ -0,0 +1,1 @@\n+a\n");
    EXPECT_EQ(unifiedDiff("a\n", "a", "e", "a"),
              "--- e\n+++ a\n@@ -1,1 +1,1 @@\n-a\n+a\n\\ No newline at end of file\n");
}

TEST(UnifiedDiff, AVeryLongDiffIsCut) {
    std::string a, b;
    for (int i = 0; i < 2000; ++i) {
        a += "old " + std::to_string(i) + "\n";
        b += "new " + std::to_string(i) + "\n";
    }
    std::string diff = unifiedDiff(a, b);
    EXPECT_NE(diff.find("more lines of diff not shown"), std::string::npos);
    EXPECT_LT(std::count(diff.begin(), diff.end(), '\n'), 410);
}

} // namespace
} // namespace rs::test
