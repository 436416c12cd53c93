// The three tools as a user runs them: exit codes, messages, atomic outputs, and pictures that
// agree across formats and thread counts.
#include "base/files.h"
#include "image/compare.h"
#include "image/image.h"
#include "prerequisites.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

struct Result {
    int status = -1;
    std::string out, err;
};

// Runs a shell command line, capturing stdout and stderr.
Result run(const std::string& command) {
    fs::path dir = fs::temp_directory_path();
    std::string outFile = (dir / ("rs_cli_out_" + std::to_string(getpid()))).string();
    std::string errFile = (dir / ("rs_cli_err_" + std::to_string(getpid()))).string();
    int raw = std::system(("(" + command + ") >" + outFile + " 2>" + errFile).c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = readFile(outFile).ok() ? *readFile(outFile) : "";
    r.err = readFile(errFile).ok() ? *readFile(errFile) : "";
    fs::remove(outFile);
    fs::remove(errFile);
    return r;
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_cli_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name)) << text;
        return path(name);
    }
    std::vector<std::string> files() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir_;
};

const std::string kRsc = RSC_PATH, kRsrun = RSRUN_PATH, kRsdump = RSDUMP_PATH;

const char* kScene = R"(SETSCREEN 40 30
SETCAMERA <0,2,-6> <0,0.5,0> <0,1,0> 50 40
SETWORLD [30,40,90] [20,20,20]
POINTLIGHT <-5,8,-4> SHADOW
NEWSURFACE floor
DIFFUSE [200,60,40]
NEWSURFACE mirror
REFLECT [220,220,220]
DIFFUSE [10,10,10]
NEWSURFACE glass
TRANSPAR [220,240,255]
REFRINDEX 1.5
DIFFUSE [0,0,0]
PLANE floor
SPHERE mirror <-0.8,0.8,0> 0.8
SPHERE glass <0.9,0.6,-0.5> 0.6
TRIANGLE floor <-3,0,3> <3,0,3> <0,3,3>
STARTRENDER
SAVEPIC out.png
SAVEPIC out.iff
SAVEPIC out.tga
STARTRENDER QUICK
SAVEPIC quick.png
)";

TEST_F(Cli, HelpAndVersionAndUsageErrors) {
    for (const std::string& tool : {kRsc, kRsrun, kRsdump}) {
        Result help = run(tool + " --help");
        EXPECT_EQ(help.status, 0) << tool;
        EXPECT_NE(help.out.find("Usage"), std::string::npos) << tool;
        Result version = run(tool + " --version");
        EXPECT_EQ(version.status, 0);
        EXPECT_NE(version.out.find(RS_VERSION_STRING), std::string::npos);
        EXPECT_EQ(run(tool).status, 2) << "no input is bad usage";
        EXPECT_EQ(run(tool + " --no-such-flag x").status, 2);
    }
}

TEST_F(Cli, CompileErrorsAreLocatedAndLeaveNoFile) {
    std::string script = write("bad.ray", "NEWSURFACE s\nSPHERE s <0,0> 1\nSPHERE t <0,0,0> 1\n");
    Result r = run(kRsc + " " + script + " -o " + path("bad.rsb"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bad.ray:2:10: error[113]:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("SPHERE s <0,0> 1\n         ^~~~~\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad.ray:3:8: error[24]:"), std::string::npos) << r.err;
    EXPECT_EQ(files(), std::vector<std::string>{"bad.ray"}) << "no output, no temporary file";
    EXPECT_EQ(run(kRsc + " " + path("missing.ray")).status, 1);
}

TEST_F(Cli, CommandsPrintsTheCommandStream) {
    std::string script =
        write("s.ray", "// comment\nNEWSURFACE s   // trailing\n\nSPHERE s <0,0,0> 1\n");
    Result r = run(kRsc + " --commands " + script);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "NEWSURFACE s\nSPHERE s <0,0,0> 1\n");
}

TEST_F(Cli, RenderEveryJobToItsSavepicNames) {
    std::string script = write("scene.ray", kScene);
    ASSERT_EQ(run(kRsc + " " + script + " -o " + path("scene.rsb")).status, 0);
    Result list = run(kRsrun + " " + path("scene.rsb") + " --list");
    EXPECT_EQ(list.status, 0);
    EXPECT_EQ(list.out,
              "job 0: 40x30 time 0:0 scene 0 -> out.png (PNG) -> out.iff (ILBM) -> out.tga (TGA)\n"
              "job 1: 40x30 time 0:0 quick scene 0 -> quick.png (PNG)\n");
    fs::create_directories(path("pictures"));
    Result r = run(kRsrun + " " + path("scene.rsb") + " -C " + path("pictures") + " --stats");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("rays/s"), std::string::npos) << "--stats prints on stderr";
    EXPECT_EQ(r.err.find("elapsed"), std::string::npos)
        << "no progress line when stderr is not a terminal";
    for (const char* name : {"out.png", "out.iff", "out.tga", "quick.png"})
        EXPECT_TRUE(fs::exists(path("pictures/") + name)) << name;
    auto png = readImage(path("pictures/out.png"));
    auto tga = readImage(path("pictures/out.tga"));
    auto ilbm = readImage(path("pictures/out.iff"));
    ASSERT_TRUE(png && tga && ilbm);
    EXPECT_EQ(png->pixels, tga->pixels);
    EXPECT_EQ(png->pixels, ilbm->pixels);
    // The picture is not blank: the mirror, the glass and the floor all differ.
    std::set<std::array<uint8_t, 3>> colours;
    for (size_t i = 0; i < png->pixels.size(); i += 3)
        colours.insert({png->pixels[i], png->pixels[i + 1], png->pixels[i + 2]});
    EXPECT_GT(colours.size(), 200u);
}

TEST_F(Cli, IlbmOutputReadsBackThroughNetpbm) {
    if (run("command -v ilbmtoppm").status != 0)
        RS_SKIP_MISSING("netpbm's ilbmtoppm is not installed");
    std::string script = write("scene.ray", kScene);
    ASSERT_EQ(run(kRsc + " " + script + " -o " + path("scene.rsb")).status, 0);
    ASSERT_EQ(run(kRsrun + " " + path("scene.rsb") + " -C " + dir_.string()).status, 0);
    ASSERT_EQ(run("ilbmtoppm " + path("out.iff") + " > " + path("netpbm.ppm")).status, 0);
    auto fromNetpbm = readImage(path("netpbm.ppm"));
    auto png = readImage(path("out.png"));
    ASSERT_TRUE(fromNetpbm && png);
    EXPECT_EQ(fromNetpbm->width, png->width);
    EXPECT_EQ(fromNetpbm->pixels, png->pixels);
}

TEST_F(Cli, OneThreadRendersTheSamePixelsAsAll) {
    std::string script = write("scene.ray", kScene);
    ASSERT_EQ(run(kRsc + " " + script + " -o " + path("scene.rsb")).status, 0);
    ASSERT_EQ(
        run(kRsrun + " " + path("scene.rsb") + " --job 0 --threads 1 -o " + path("one.png")).status,
        0);
    ASSERT_EQ(run(kRsrun + " " + path("scene.rsb") + " --job 0 -o " + path("all.png")).status, 0);
    ASSERT_EQ(run(kRsrun + " " + path("scene.rsb") + " --job 0 --threads 7 -o " + path("seven.png"))
                  .status,
              0);
    auto one = readImage(path("one.png")), all = readImage(path("all.png")),
         seven = readImage(path("seven.png"));
    ASSERT_TRUE(one && all && seven);
    EXPECT_EQ(one->pixels, all->pixels);
    EXPECT_EQ(one->pixels, seven->pixels);
}

TEST_F(Cli, RsrunRefusesBadFilesAndBadRequests) {
    write("junk.rsb", "this is not a scene file at all, just text");
    Result junk = run(kRsrun + " " + path("junk.rsb"));
    EXPECT_EQ(junk.status, 1);
    EXPECT_NE(junk.err.find("not a RayStorm scene file"), std::string::npos) << junk.err;
    std::string script = write("scene.ray", kScene);
    ASSERT_EQ(run(kRsc + " " + script + " -o " + path("scene.rsb")).status, 0);
    EXPECT_EQ(run(kRsrun + " " + path("scene.rsb") + " --job 5").status, 2);
    EXPECT_EQ(run(kRsrun + " " + path("scene.rsb") + " -o " + path("x.png")).status, 2)
        << "two jobs: -o needs --job";
    Result ext = run(kRsrun + " " + path("scene.rsb") + " --job 0 -o " + path("x.unknown"));
    EXPECT_EQ(ext.status, 1);
    EXPECT_NE(ext.err.find("extension"), std::string::npos);
    Result dir = run(kRsrun + " " + path("scene.rsb") + " --job 0 -o " + path("no/such/dir/x.png"));
    EXPECT_EQ(dir.status, 1);
    EXPECT_FALSE(fs::exists(path("x.unknown")));
    // A truncated copy is refused with a message, not a crash.
    auto bytes = readFile(path("scene.rsb"));
    ASSERT_TRUE(bytes);
    write("cut.rsb", bytes->substr(0, bytes->size() / 2));
    Result cut = run(kRsrun + " " + path("cut.rsb"));
    EXPECT_EQ(cut.status, 1);
    EXPECT_FALSE(cut.err.empty());
}

// What rsdump prints is checked whole by the text-driven cases (tests/text/dump, tests/text/json);
// here what they cannot see: both forms print the same text for the same file every time, and a
// file that is not there is refused.
TEST_F(Cli, RsdumpIsStableAndRefusesAMissingFile) {
    std::string script = write("scene.ray", kScene);
    ASSERT_EQ(run(kRsc + " " + script + " -o " + path("scene.rsb")).status, 0);
    for (const std::string& form : {std::string(), std::string(" --json")}) {
        Result first = run(kRsdump + form + " " + path("scene.rsb"));
        EXPECT_EQ(first.status, 0) << form;
        EXPECT_GT(first.out.size(), 1000u) << form;
        EXPECT_EQ(first.out, run(kRsdump + form + " " + path("scene.rsb")).out) << form;
    }
    Result missing = run(kRsdump + " " + path("nothing.rsb"));
    EXPECT_EQ(missing.status, 1);
    EXPECT_EQ(missing.out, "");
    EXPECT_EQ(missing.err.rfind("rsdump: error: ", 0), 0u) << missing.err;
}

} // namespace
} // namespace rs
