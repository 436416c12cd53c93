// Animations from make: rsc --depfile, rsrun --makefile and --stamps, --time and --frames.
#include "base/files.h"
#include "image/image.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <thread>

namespace rs {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    int status = -1;
    std::string out, err;
};

class Pipeline : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_pipe_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& n) const { return (dir_ / n).string(); }
    void write(const std::string& n, const std::string& text) const {
        std::ofstream(dir_ / n) << text;
    }
    // Runs a command line in the test's directory.
    Outcome run(const std::string& command) const {
        std::string out = path(".out"), err = path(".err");
        int raw = std::system(
            ("cd '" + dir_.string() + "' && (" + command + ") >" + out + " 2>" + err).c_str());
        Outcome o;
        o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        o.out = *readFile(out);
        o.err = *readFile(err);
        return o;
    }
    static int count(const std::string& text, const std::string& what) {
        int n = 0;
        for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }
    // make compares times in whole seconds on some file systems; step past them.
    static void nextSecond() { std::this_thread::sleep_for(std::chrono::milliseconds(1100)); }
    fs::path dir_;
};

const std::string kRsc = RSC_PATH, kRsrun = RSRUN_PATH;

TEST_F(Pipeline, DepfileListsExactlyTheFilesTheCompileRead) {
    Image pic = Image::blank(4, 4);
    ASSERT_TRUE(writeImage(path("pic.png"), pic, ImageFormat::Png));
    ASSERT_TRUE(writeImage(path("back.png"), pic, ImageFormat::Png));
    write("part.ray", "NEWSURFACE s\nBRUSH pic.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\n");
    write("obj.nff", "s 0 0 0 1\n");
    write("unused.png", "not read");
    write("scene.ray", "INCLUDE part.ray\nSETWORLD [0,0,0] BACKDROP=back.png\nLOADOBJ obj.nff\n"
                       "IMTEXTURE checker.itx\nSTARTRENDER\n");
    Outcome o = run(kRsc + " scene.ray -o scene.rsb --depfile scene.d");
    ASSERT_EQ(o.status, 0) << o.err;
    std::string d = *readFile(path("scene.d"));
    // The rule: target, the script, then every file read; an empty rule for each of those.
    std::istringstream in(d.substr(0, d.find("\n\n")));
    std::string rule((std::istreambuf_iterator<char>(in)), {});
    for (std::string s : {"\\\n", "\n"})
        for (size_t at; (at = rule.find(s)) != std::string::npos;) rule.replace(at, s.size(), " ");
    std::istringstream words(rule);
    std::vector<std::string> tokens{std::istream_iterator<std::string>(words), {}};
    ASSERT_GE(tokens.size(), 2u);
    EXPECT_EQ(tokens[0], "scene.rsb:");
    std::set<std::string> files(tokens.begin() + 1, tokens.end());
    EXPECT_EQ(files,
              (std::set<std::string>{"scene.ray", "part.ray", "pic.png", "back.png", "obj.nff"}));
    EXPECT_NE(d.find("\npart.ray:\n"), std::string::npos) << d;
}

TEST_F(Pipeline, TouchingADependencyRebuildsOnlyThatScene) {
    Image pic = Image::blank(4, 4);
    ASSERT_TRUE(writeImage(path("a.png"), pic, ImageFormat::Png));
    ASSERT_TRUE(writeImage(path("b.png"), pic, ImageFormat::Png));
    write("a.ray", "NEWSURFACE s\nBRUSH a.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\nSTARTRENDER\n");
    write("b.ray", "NEWSURFACE s\nBRUSH b.png COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\nSTARTRENDER\n");
    write("Makefile", "all: a.rsb b.rsb\n%.rsb: %.ray\n\t" + kRsc +
                          " -q $< -o $@ --depfile $*.d\n-include a.d b.d\n");
    ASSERT_EQ(run("make").status, 0);
    EXPECT_EQ(count(run("make -n").out, "rsc"), 0) << "nothing to do";
    nextSecond();
    run("touch a.png");
    Outcome o = run("make");
    EXPECT_EQ(count(o.out, "a.ray"), 1) << o.out;
    EXPECT_EQ(count(o.out, "b.ray"), 0) << o.out;
}

const char* kThreeFrames = R"(SETSCREEN 24 16
NEWSURFACE s
DIFFUSE [200,50,50]
POINTLIGHT <0,5,-5>
SPHERE s <0,0,0> 2
SETCAMERA <0,0,-10>
STARTRENDER
SAVEPIC out/f0.png
SETCAMERA <1,0,-10>
STARTRENDER
SAVEPIC out/f1.png
SETCAMERA <2,0,-10>
STARTRENDER
SAVEPIC out/f2.png
)";

TEST_F(Pipeline, MakeRendersEveryPictureAndAgainOnlyWhatChanged) {
    write("anim.ray", kThreeFrames);
    write("Makefile", "all: pictures\nanim.rsb: anim.ray\n\t" + kRsc +
                          " -q anim.ray -o anim.rsb\n"
                          "anim.mk: anim.rsb\n\t" +
                          kRsrun +
                          " anim.rsb --makefile > anim.mk\n"
                          "include anim.mk\npictures: $(ANIM_PICTURES)\n");
    Outcome first = run("make -j2");
    ASSERT_EQ(first.status, 0) << first.out << first.err;
    EXPECT_EQ(count(first.out, "--job"), 3) << first.out;
    for (const char* f : {"out/f0.png", "out/f1.png", "out/f2.png"})
        EXPECT_TRUE(fs::exists(path(f))) << f;
    nextSecond();
    // Recompiling an unchanged script renders nothing again.
    run("touch anim.ray");
    Outcome same = run("make -j2");
    EXPECT_EQ(count(same.out, "--job"), 0) << same.out;
    nextSecond();
    // Moving the second camera re-renders the second picture only.
    std::string changed = kThreeFrames;
    changed.replace(changed.find("SETCAMERA <1,0,-10>"), 19, "SETCAMERA <1,1,-10>");
    write("anim.ray", changed);
    Outcome again = run("make -j2");
    EXPECT_EQ(count(again.out, "--job"), 1) << again.out;
    EXPECT_EQ(count(again.out, "--job 1 "), 1) << again.out;
}

TEST_F(Pipeline, TimeAndFramesRenderAnyTime) {
    write("roll.ray", "SETSCREEN 32 24\nNEWSURFACE s\nDIFFUSE [255,255,255]\nPOINTLIGHT <0,0,-20>\n"
                      "NEWACTOR a\nPOSITION 0 10 <5,0,0>\nSPHERE s <-2,0,0> 1 ACTOR a\n"
                      "STARTRENDER FROM 3 TO 3\nSAVEPIC scripted.png\n");
    ASSERT_EQ(run(kRsc + " roll.ray -o roll.rsb").status, 0);
    ASSERT_EQ(run(kRsrun + " roll.rsb --quiet").status, 0);
    ASSERT_EQ(run(kRsrun + " roll.rsb --time 3 -o t3.png").status, 0);
    ASSERT_EQ(run(kRsrun + " roll.rsb --time 7.5:7.5 -o t75.png").status, 0);
    Outcome frames = run(kRsrun + " roll.rsb --frames 2-4 -o 'f%02d.png'");
    ASSERT_EQ(frames.status, 0) << frames.err;
    for (const char* f : {"f02.png", "f03.png", "f04.png"}) EXPECT_TRUE(fs::exists(path(f))) << f;
    auto scripted = readImage(path("scripted.png")), t3 = readImage(path("t3.png")),
         f3 = readImage(path("f03.png")), t75 = readImage(path("t75.png"));
    ASSERT_TRUE(scripted && t3 && f3 && t75);
    EXPECT_EQ(t3->pixels, scripted->pixels) << "--time 3 is the scripted job's time";
    EXPECT_EQ(f3->pixels, scripted->pixels) << "frame 3 is time 3 (this job's shutter is empty)";
    EXPECT_NE(t75->pixels, scripted->pixels);
    EXPECT_EQ(run(kRsrun + " roll.rsb --time -1 -o x.png").status, 2);
    EXPECT_EQ(run(kRsrun + " roll.rsb --time 5:2 -o x.png").status, 2);
    EXPECT_EQ(run(kRsrun + " roll.rsb --frames 2-4 -o plain.png").status, 2)
        << "needs a %d pattern";
    EXPECT_EQ(run(kRsrun + " roll.rsb --frames 4-2 -o 'f%d.png'").status, 2);
}

} // namespace
} // namespace rs
