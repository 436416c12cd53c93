// The tools start without OpenImageIO (issue 18): rsc, rsdump, `rsrun --list` and rsrun
// rendering to PNG, TGA and ILBM never load it, as the dynamic linker's own list of what it
// loads (LD_DEBUG=libs, dlopen included) shows; rendering to JPEG does, which proves the check
// can fail. A missing or broken codec module is a clear error, exit 1, and no file.
#include "base/files.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/wait.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

const std::string kRsc = RSC_PATH, kRsrun = RSRUN_PATH, kRsdump = RSDUMP_PATH;

const char* kTinyScene = R"(SETSCREEN 8 8
SETCAMERA <0,0,-5> <0,0,0> <0,1,0> 45 45
POINTLIGHT <5,5,-5> [255,255,255]
NEWSURFACE s
SPHERE s <0,0,0> 1
STARTRENDER
SAVEPIC tiny.png
)";

struct Result {
    int status = -1;
    std::string out, err;
};

class Startup : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rs_startup_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out");
        std::ofstream(path("tiny.ray")) << kTinyScene;
        Result compiled = run(kRsc + " " + path("tiny.ray") + " -o " + path("tiny.rsb"));
        ASSERT_EQ(compiled.status, 0) << compiled.err;
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    // Runs a shell command line with `environment` (NAME=value ...) in front of it.
    Result run(const std::string& command, const std::string& environment = "") const {
        std::string outFile = path("stdout.txt"), errFile = path("stderr.txt");
        int raw =
            std::system((environment + " " + command + " >" + outFile + " 2>" + errFile).c_str());
        Result r;
        r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        r.out = readFile(outFile).ok() ? *readFile(outFile) : "";
        r.err = readFile(errFile).ok() ? *readFile(errFile) : "";
        return r;
    }

    // The command's exit status, and whether the dynamic linker loaded OpenImageIO for it.
    std::pair<int, bool> loadsOpenImageIO(const std::string& command) const {
        Result r = run(command, "LD_DEBUG=libs");
        EXPECT_NE(r.err.find("calling init"), std::string::npos)
            << "LD_DEBUG=libs printed nothing; the check would prove nothing:\n"
            << r.err.substr(0, 2000);
        return {r.status, r.err.find("libOpenImageIO") != std::string::npos};
    }

    std::vector<std::string> outputs() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_ / "out")) {
            names.push_back(e.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

    fs::path dir_;
};

TEST_F(Startup, OnlyJpegLoadsOpenImageIO) {
    std::string scene = path("tiny.rsb");
    for (const std::string& command :
         {kRsc + " " + path("tiny.ray") + " -o " + path("again.rsb"), kRsdump + " " + scene,
          kRsrun + " " + scene + " --list", kRsrun + " " + scene + " -q -o " + path("out/t.png"),
          kRsrun + " " + scene + " -q -o " + path("out/t.tga"),
          kRsrun + " " + scene + " -q -o " + path("out/t.iff"),
          kRsrun + " " + scene + " -q -o " + path("out/c.png") + " --compare " +
              path("out/t.png")}) {
        SCOPED_TRACE(command);
        auto [status, loaded] = loadsOpenImageIO(command);
        EXPECT_EQ(status, 0);
        EXPECT_FALSE(loaded) << "OpenImageIO was loaded";
    }
    EXPECT_EQ(outputs(), (std::vector<std::string>{"c.png", "t.iff", "t.png", "t.tga"}));

    auto [status, loaded] = loadsOpenImageIO(kRsrun + " " + scene + " -q -o " + path("out/t.jpg"));
    EXPECT_EQ(status, 0);
    EXPECT_TRUE(loaded) << "a JPEG must load OpenImageIO through the codec module";
    EXPECT_TRUE(fs::exists(path("out/t.jpg")));
}

TEST_F(Startup, MissingModuleIsAnErrorNamingWhereAndWhy) {
    std::string missing = "RS_CODEC_MODULE=" + path("nowhere/rs_codec_oiio.so");
    Result r = run(kRsrun + " " + path("tiny.rsb") + " -q -o " + path("out/t.jpg"), missing);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("rsrun: error: job 0: cannot encode '" + path("out/t.jpg") +
                         "': writing JPEG needs the OpenImageIO codec module rs_codec_oiio.so: "
                         "RS_CODEC_MODULE names " +
                         path("nowhere/rs_codec_oiio.so") + ", which does not exist"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(outputs().empty()) << "no picture and no temporary file";

    // PNG, TGA and ILBM do not need it.
    r = run(kRsrun + " " + path("tiny.rsb") + " -q -o " + path("out/t.png"), missing);
    EXPECT_EQ(r.status, 0) << r.err;

    // A brush that needs the module fails the compile, naming the brush file.
    std::ofstream(path("jpeg.ray"))
        << "NEWSURFACE s\nBRUSH " << path("brush.jpg") << " COLOR FLAT <0,0,0> <0,0,0> <1,1,1>\n";
    std::ofstream jpeg(path("brush.jpg"), std::ios::binary);
    jpeg << std::string("\xFF\xD8\xFF\xE0", 4) << "a JPEG needs the module";
    jpeg.close();
    r = run(kRsc + " " + path("jpeg.ray") + " -o " + path("jpeg.rsb"), missing);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(path("brush.jpg") + ": reading JPEG needs the OpenImageIO codec module"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(path("jpeg.rsb")));
}

TEST_F(Startup, BrokenModuleIsAnErrorNamingTheFile) {
    std::ofstream(path("rs_codec_oiio.so")) << "not a shared library\n";
    Result r = run(kRsrun + " " + path("tiny.rsb") + " -q -o " + path("out/t.jpg"),
                   "RS_CODEC_MODULE=" + path("rs_codec_oiio.so"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("JPEG needs the OpenImageIO codec module rs_codec_oiio.so: cannot load " +
                         path("rs_codec_oiio.so") + ": "),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(outputs().empty());
}

} // namespace
} // namespace rs
