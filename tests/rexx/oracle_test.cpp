// Compares rsc's REXX interpreter with Regina REXX (the oracle, see oracle_host.cpp) on every
// program of tests/rexx/corpus and on the original RayStorm scripts: the same SAY lines, the
// same commands for RAYSTORM, the same skipped commands, the same end. Each corpus program's
// Regina output is committed beside it (NAME.expected), so the comparison runs without Regina
// too; with Regina the live comparison also checks that the committed files are still Regina's
// (and tools/update-expected rewrites them from it).
#include "expected_output.h"
#include "harness.h"
#include "prerequisites.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace fs = std::filesystem;
using rs::rexx::test::runOurs;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs the oracle on a program; Regina wants an explicit path, so the path is absolute.
// Regina can loop forever on some arithmetic (and ignores SIGTERM), hence the hard timeout.
std::vector<std::string> runOracle(const fs::path& program) {
    std::string cmd = std::string("timeout -s KILL 60 '") + RS_REXX_ORACLE + "' '" +
                      fs::absolute(program).string() + "' 2>/dev/null";
    std::vector<std::string> lines;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return lines;
    std::string line;
    std::array<char, 4096> buf;
    while (size_t n = std::fread(buf.data(), 1, buf.size(), p)) {
        for (size_t i = 0; i < n; ++i) {
            if (buf[i] == '\n') {
                lines.push_back(line);
                line.clear();
            } else {
                line.push_back(buf[i]);
            }
        }
    }
    if (!line.empty()) lines.push_back(line);
    pclose(p);
    return lines;
}

bool haveOracle() {
    return std::string(RS_REXX_ORACLE).size() > 0 && fs::exists(RS_REXX_ORACLE);
}

// The oracle's lines as one text, as NAME.expected holds them.
std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

fs::path expectedFileOf(const fs::path& program) {
    return fs::path(program).replace_extension(".expected");
}

// With `committed`, Regina's output must also be the program's committed expected output (in
// update mode it is written there).
void compareWithOracle(const fs::path& program, bool committed = false) {
    SCOPED_TRACE(program.string());
    std::vector<std::string> expected = runOracle(program);
    ASSERT_FALSE(expected.empty()) << "the oracle printed nothing for " << program;
    if (committed) rs::test::expectMatchesFile(expectedFileOf(program), joined(expected));
    rs::rexx::test::Run ours = runOurs(program.string(), readText(program));
    size_t n = std::max(expected.size(), ours.events.size());
    for (size_t i = 0; i < n; ++i) {
        std::string e = i < expected.size() ? expected[i] : "<missing>";
        std::string o = i < ours.events.size() ? ours.events[i] : "<missing>";
        ASSERT_EQ(e, o) << "first difference at event " << i + 1;
    }
}

std::vector<fs::path> programsIn(const fs::path& dir,
                                 std::initializer_list<const char*> extensions) {
    std::vector<fs::path> files;
    if (!fs::is_directory(dir)) return files;
    for (const auto& entry : fs::directory_iterator(dir))
        for (const char* ext : extensions)
            if (entry.path().extension() == ext) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

// Without Regina: our interpreter against the Regina output committed beside each program.
TEST(RexxCorpus, OursMatchesReginasCommittedOutput) {
    auto files = programsIn(fs::path(RS_TEST_DIR) / "corpus", {".rexx"});
    ASSERT_GE(files.size(), 20u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        fs::path expectedFile = expectedFileOf(f);
        std::ifstream in(expectedFile, std::ios::binary);
        ASSERT_TRUE(in) << "no committed Regina output " << expectedFile
                        << " (tools/update-expected writes it with Regina installed)";
        std::ostringstream expected;
        expected << in.rdbuf();
        std::string ours = joined(runOurs(f.string(), readText(f)).events);
        if (ours != expected.str())
            ADD_FAILURE() << "our interpreter differs from Regina:\n"
                          << rs::test::unifiedDiff(expected.str(), ours,
                                                   expectedFile.string() + " (Regina)", "ours");
    }
}

TEST(RexxOracle, Corpus) {
    if (!haveOracle())
        RS_SKIP_MISSING("Regina REXX (libregina3-dev) is not installed: no oracle to compare with");
    auto files = programsIn(fs::path(RS_TEST_DIR) / "corpus", {".rexx"});
    ASSERT_GE(files.size(), 20u);
    for (const auto& f : files) compareWithOracle(f, true);
    std::printf("compared %zu corpus programs with Regina\n", files.size());
}

TEST(RexxOracle, OriginalScripts) {
    if (!haveOracle())
        RS_SKIP_MISSING("Regina REXX (libregina3-dev) is not installed: no oracle to compare with");
    fs::path dir = fs::path(RS_SHARED_DIR) / "scenes" / "original" / "arexx";
    auto files = programsIn(dir, {".ray", ".sce"});
    if (files.empty()) RS_SKIP_MISSING("the original scripts are not at " << dir);
    EXPECT_EQ(files.size(), 26u);
    for (const auto& f : files) compareWithOracle(f);
    std::printf("compared %zu original scripts with Regina\n", files.size());
}
