// Text-driven tests of the tools: each input script has a committed expected output beside it
// (or, for scripts read in place, in a directory of its own here), the runner produces the
// output again with the built rsc and rsdump and diffs it whole. docs/tools.md describes the
// layout; tools/update-expected rewrites the expectations from the current build.
#include "expected_output.h"
#include "prerequisites.h"

#include <algorithm>
#include <cctype>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

// What a case checks, named by its expected file's extension.
enum class Kind {
    Commands,    // .commands: `rsc --commands INPUT`, the command stream on stdout
    Diagnostics, // .diagnostics: `rsc INPUT -o SCRATCH`, the messages on stderr and the status
    Dump,        // .dump: INPUT compiled, then `rsdump` of the scene file
    Json,        // .json: the same with `rsdump --json`
};

std::string extensionOf(Kind kind) {
    switch (kind) {
    case Kind::Commands:
        return ".commands";
    case Kind::Diagnostics:
        return ".diagnostics";
    case Kind::Dump:
        return ".dump";
    case Kind::Json:
        return ".json";
    }
    return {};
}

// A directory of expectations under tests/text, all of one kind, and where their inputs are.
struct Suite {
    std::string dir;
    Kind kind;
    fs::path inputs;
    std::vector<std::string> extensions; // of the input files
    bool recursive = false;
    std::string missing; // what is missing when `inputs` is absent; "" when it is ours
};

const std::vector<Suite>& suites() {
    static const std::vector<Suite> kSuites = {
        {"diagnostics",
         Kind::Diagnostics,
         fs::path(RS_TEST_DIR) / "diagnostics",
         {".ray"},
         false,
         ""},
        {"commands", Kind::Commands, fs::path(RS_TEST_DIR) / "commands", {".ray"}, false, ""},
        {"dump", Kind::Dump, fs::path(RS_TEST_DIR) / "dump", {".ray"}, false, ""},
        {"json", Kind::Json, fs::path(RS_TEST_DIR) / "json", {".ray"}, false, ""},
        // Our own example scenes and the original Amiga scripts, read where they are.
        {"scenes", Kind::Commands, fs::path(RS_SOURCE_DIR) / "scenes", {".ray"}, true, ""},
        {"original",
         Kind::Commands,
         fs::path(RS_SHARED_DIR) / "scenes" / "original" / "arexx",
         {".ray", ".sce"},
         false,
         "the original Amiga scripts of the shared reference directory"},
    };
    return kSuites;
}

struct Case {
    const Suite* suite = nullptr;
    fs::path input;      // empty when the expectation has no input (any more)
    fs::path expected;   // the committed output
    std::string name;    // for the test's name: suite, then the input's path without extension
    std::string problem; // why the case cannot be run as it is laid out
};

std::vector<fs::path> filesUnder(const fs::path& dir, bool recursive,
                                 const std::vector<std::string>& extensions) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return files;
    auto take = [&](const fs::directory_entry& e) {
        if (!e.is_regular_file()) return;
        if (std::find(extensions.begin(), extensions.end(), e.path().extension().string()) !=
            extensions.end())
            files.push_back(e.path());
    };
    if (recursive)
        for (const auto& e : fs::recursive_directory_iterator(dir)) take(e);
    else
        for (const auto& e : fs::directory_iterator(dir)) take(e);
    std::sort(files.begin(), files.end());
    return files;
}

std::string testNameOf(const std::string& suite, const fs::path& relativeStem) {
    std::string name = suite + "_" + relativeStem.generic_string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

// Every input with its expectation, and every expectation, with or without its input.
std::vector<Case> discoverCases() {
    std::vector<Case> cases;
    for (const Suite& s : suites()) {
        fs::path expectations = fs::path(RS_TEST_DIR) / s.dir;
        std::map<fs::path, Case> byExpected;
        for (const fs::path& input : filesUnder(s.inputs, s.recursive, s.extensions)) {
            fs::path stem = fs::relative(input, s.inputs).replace_extension();
            fs::path expected = expectations / stem;
            expected += extensionOf(s.kind);
            auto [it, added] = byExpected.try_emplace(
                expected, Case{&s, input, expected, testNameOf(s.dir, stem), ""});
            if (!added)
                it->second.problem = it->second.input.string() + " and " + input.string() +
                                     " would share " + expected.string() + "; rename one";
        }
        for (const fs::path& expected :
             filesUnder(expectations, s.recursive, {extensionOf(s.kind)}))
            if (!byExpected.count(expected)) {
                fs::path stem = fs::relative(expected, expectations).replace_extension();
                byExpected[expected] = {&s, {}, expected, testNameOf(s.dir, stem), ""};
            }
        for (auto& [path, c] : byExpected) cases.push_back(std::move(c));
    }
    return cases;
}

struct ToolRun {
    std::string out, err;
    int status = -1; // the exit status, or 128 + the signal that ended it
};

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs argv[0] with the arguments in `cwd`, stdout and stderr captured through files in
// `scratch` (pipes could fill up and stall the child while we wait for it).
ToolRun runTool(const std::vector<std::string>& argv, const fs::path& cwd,
                const fs::path& scratch) {
    const fs::path outPath = scratch / "stdout", errPath = scratch / "stderr";
    pid_t pid = fork();
    if (pid == 0) {
        int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out < 0 || err < 0 || ::chdir(cwd.c_str()) != 0) _exit(126);
        ::dup2(out, 1);
        ::dup2(err, 2);
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execv(args[0], args.data());
        _exit(127);
    }
    ToolRun r;
    int raw = 0;
    if (pid < 0 || ::waitpid(pid, &raw, 0) != pid) return r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = readText(outPath);
    r.err = readText(errPath);
    return r;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
    if (from.empty()) return;
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
}

// Paths that differ between machines, written as names: the scratch directory, the shared
// reference directory and the source tree. The tools run in the input's directory with its
// bare name, so most paths in their output are relative already.
std::string normalised(std::string text, const fs::path& scratch) {
    std::vector<std::pair<std::string, std::string>> roots = {
        {scratch.string(), "<scratch>"},
        {RS_SHARED_DIR, "<shared>"},
        {fs::weakly_canonical(RS_SHARED_DIR).string(), "<shared>"},
        {RS_SOURCE_DIR, "<source>"},
        {fs::weakly_canonical(RS_SOURCE_DIR).string(), "<source>"},
    };
    // The longest first, in case one directory is inside another.
    std::sort(roots.begin(), roots.end(),
              [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    for (const auto& [from, to] : roots) replaceAll(text, from, to);
    return text;
}

// A stream in a section of the transcript: a heading, unless it is the first, and its text,
// ended by a newline that says so when the stream had none.
void appendSection(std::string& transcript, const std::string& heading, const std::string& text) {
    if (!heading.empty()) transcript += "--- " + heading + "\n";
    transcript += text;
    if (!text.empty() && text.back() != '\n') transcript += "\n--- (no newline at the end)\n";
}

const std::string kRsc = RSC_PATH, kRsdump = RSDUMP_PATH;

// The transcript a case's expected file holds: the kind's own stream first, then any other
// output that is not empty and the exit status when it is not 0 (always, for diagnostics).
std::string transcriptOf(const Case& c, const fs::path& scratch) {
    const fs::path dir = c.input.parent_path();
    const std::string name = c.input.filename().string();
    std::string t;
    switch (c.suite->kind) {
    case Kind::Commands: {
        ToolRun r = runTool({kRsc, "--commands", name}, dir, scratch);
        appendSection(t, "", r.out);
        if (!r.err.empty()) appendSection(t, "rsc stderr", r.err);
        if (r.status != 0) t += "--- rsc exit status " + std::to_string(r.status) + "\n";
        break;
    }
    case Kind::Diagnostics: {
        ToolRun r = runTool({kRsc, name, "-o", (scratch / "out.rsb").string()}, dir, scratch);
        appendSection(t, "", r.err);
        if (!r.out.empty()) appendSection(t, "rsc stdout", r.out);
        t += "--- rsc exit status " + std::to_string(r.status) + "\n";
        break;
    }
    case Kind::Dump:
    case Kind::Json: {
        const std::string scene = (scratch / (c.input.stem().string() + ".rsb")).string();
        ToolRun compiled = runTool({kRsc, name, "-o", scene}, dir, scratch);
        if (compiled.status != 0) {
            ADD_FAILURE() << "a dump case must compile; rsc exited with " << compiled.status
                          << ":\n"
                          << compiled.err;
            return {};
        }
        std::vector<std::string> dump = {kRsdump, scene};
        if (c.suite->kind == Kind::Json) dump.push_back("--json");
        ToolRun r = runTool(dump, scratch, scratch);
        appendSection(t, "", r.out);
        if (!compiled.err.empty()) appendSection(t, "rsc stderr", compiled.err);
        if (!r.err.empty()) appendSection(t, "rsdump stderr", r.err);
        if (r.status != 0) t += "--- rsdump exit status " + std::to_string(r.status) + "\n";
        break;
    }
    }
    return normalised(t, scratch);
}

// GoogleTest (and CTest's test names) show a case as its expected file under tests/text, not
// as its bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << fs::relative(c.expected, RS_TEST_DIR).generic_string();
}

class TextCase : public ::testing::TestWithParam<Case> {};

TEST_P(TextCase, MatchesItsExpectedOutput) {
    const Case& c = GetParam();
    SCOPED_TRACE(c.expected.string());
    if (!c.problem.empty()) FAIL() << c.problem;
    if (c.input.empty()) {
        std::error_code ec;
        if (!fs::is_directory(c.suite->inputs, ec) && !c.suite->missing.empty())
            RS_SKIP_MISSING(c.suite->missing << " are not at " << c.suite->inputs.string());
        if (test::updatingExpectations()) {
            fs::remove(c.expected);
            return;
        }
        FAIL() << c.expected << " has no input in " << c.suite->inputs
               << " (tools/update-expected removes it)";
    }
    fs::path scratch =
        fs::temp_directory_path() / ("rs_text_" + std::to_string(::getpid()) + "_" + c.name);
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    std::string transcript = transcriptOf(c, scratch);
    fs::remove_all(scratch);
    if (HasFailure()) return;
    test::expectMatchesFile(c.expected, transcript);
}

INSTANTIATE_TEST_SUITE_P(Text, TextCase, ::testing::ValuesIn(discoverCases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             return param.param.name;
                         });

// The corpus keeps its size: a suite that lost its cases would otherwise pass with nothing.
TEST(TextCases, EverySuiteHasItsCases) {
    std::map<std::string, size_t> counts;
    for (const Case& c : discoverCases()) ++counts[c.suite->dir];
    EXPECT_GE(counts["diagnostics"], 10u);
    EXPECT_GE(counts["commands"], 5u);
    EXPECT_GE(counts["dump"], 6u);
    EXPECT_GE(counts["json"], 1u);
    EXPECT_GE(counts["scenes"], 10u);
    EXPECT_EQ(counts["original"], 26u);
}

} // namespace
} // namespace rs
