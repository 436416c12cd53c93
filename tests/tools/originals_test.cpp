// The 24 original example scripts (and the two Scenario ones), unmodified, through rsc: every
// one prints its command stream; those whose features and files exist compile to a scene file;
// the others fail with a located error that names what is missing.
#include "base/files.h"
#include "image/image.h"
#include "prerequisites.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <sys/wait.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    int status;
    std::string err;
};

Outcome runRsc(const std::string& args) {
    std::string errFile =
        (fs::temp_directory_path() / ("rs_orig_err_" + std::to_string(getpid()))).string();
    int raw =
        std::system((std::string(RSC_PATH) + " " + args + " >/dev/null 2>" + errFile).c_str());
    Outcome o{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1,
              readFile(errFile).ok() ? *readFile(errFile) : ""};
    fs::remove(errFile);
    return o;
}

std::string arexxDir() {
    std::string dir = std::string(RS_SHARED_DIR) + "/scenes/original/arexx";
    std::error_code ec;
    return fs::is_directory(dir, ec) ? dir : "";
}

TEST(OriginalScripts, EveryScriptPrintsItsCommandStream) {
    std::string dir = arexxDir();
    if (dir.empty())
        RS_SKIP_MISSING("the original scripts (" << RS_SHARED_DIR
                                                 << "/scenes/original/arexx) are absent");
    int scripts = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        ++scripts;
        Outcome o = runRsc("--commands " + e.path().string());
        EXPECT_EQ(o.status, 0) << e.path() << "\n" << o.err;
    }
    EXPECT_EQ(scripts, 26);
}

// What compiling each script gives today: "" compiles; otherwise text the first error must
// contain. As features arrive, entries move to "".
const std::map<std::string, std::string> kExpected = {
    {"attrtest.ray", ""},
    {"attrtest1.ray", ""},
    {"backdrop.ray", ""},
    {"bounce.ray", ""},
    {"brush.ray", ""},
    {"bump.ray", ""},
    {"checker.ray", "error[17]: LOADOBJ: cannot find object 'cube.iob'"},
    {"chess.ray", "error[17]: LOADOBJ: cannot find object 'chess.rob'"},
    {"coin.ray", "error[17]: LOADOBJ: cannot find object 'coin.iob'"},
    {"default.ray", ""},
    {"dof.ray", ""},
    {"dolphins.ray", "error[17]: LOADOBJ: cannot find object 'dolphins.3ds'"},
    {"eight.ray", "error[17]: LOADOBJ: cannot find object 'eight_queue.iob'"},
    {"fog.ray", ""},
    {"fog1.ray", ""},
    {"im_texture.ray", "error[8]: IMTEXTURE: unknown Imagine texture 'frogskin.itx'"},
    {"logo.ray", "error[17]: LOADOBJ: cannot find object 'logo.iob'"},
    {"marble.ray", ""},
    {"randomsph.ray", "error[17]: LOADOBJ: cannot find object 'randomsphere.iob'"},
    {"simple.ray", ""},
    {"sunflare.ray", "error[11]: SETWORLD: cannot find picture 'stars.png'"},
    {"supersample.ray", ""},
    {"textures.ray", "error[17]: LOADOBJ: cannot find object 'cube.iob'"},
    {"wood.ray", ""},
    {"fractal.sce", ""},
    {"getname.sce", ""},
};

TEST(OriginalScripts, CompileOrFailWithALocatedReason) {
    std::string dir = arexxDir();
    if (dir.empty()) RS_SKIP_MISSING("the original scripts are absent");
    fs::path out = fs::temp_directory_path() / ("rs_orig_" + std::to_string(getpid()));
    fs::create_directories(out);
    for (const auto& [name, expected] : kExpected) {
        std::string rsb = (out / (name + ".rsb")).string();
        Outcome o = runRsc("'" + dir + "/" + name + "' -o '" + rsb + "'");
        if (expected.empty()) {
            EXPECT_EQ(o.status, 0) << name << "\n" << o.err;
            EXPECT_TRUE(fs::exists(rsb)) << name;
        } else {
            EXPECT_EQ(o.status, 1) << name;
            EXPECT_NE(o.err.find(expected), std::string::npos) << name << ":\n" << o.err;
            // Located: the script's own name, a line and a column.
            EXPECT_NE(o.err.find(name + ":"), std::string::npos) << o.err;
            EXPECT_FALSE(fs::exists(rsb)) << name;
        }
    }
    fs::remove_all(out);
}

// The scripts that compile also render: every picture they save is there and is not blank, and
// those the original renderer's pictures exist for match them (the same measure as the
// command-stream test in render_test: a few rim pixels may differ).
TEST(OriginalScripts, TheCompilingOnesRenderWithTheRexxFrontEnd) {
    std::string dir = arexxDir();
    if (dir.empty()) RS_SKIP_MISSING("the original scripts are absent");
    fs::path out = fs::temp_directory_path() / ("rs_orig_render_" + std::to_string(getpid()));
    fs::create_directories(out);
    int rendered = 0;
    for (const auto& [name, expected] : kExpected) {
        if (!expected.empty() || fs::path(name).extension() != ".ray" || name == "default.ray")
            continue;
        std::string rsb = (out / (name + ".rsb")).string();
        ASSERT_EQ(runRsc("'" + dir + "/" + name + "' -o '" + rsb + "'").status, 0) << name;
        int raw = std::system((std::string(RSRUN_PATH) + " '" + rsb + "' -C '" + out.string() +
                               "' --quiet 2>/dev/null")
                                  .c_str());
        ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << name;
        ++rendered;
    }
    EXPECT_EQ(rendered, 13);
    int pictures = 0;
    for (const auto& e : fs::directory_iterator(out)) {
        if (e.path().extension() == ".rsb") continue;
        auto img = readImage(e.path().string());
        ASSERT_TRUE(img) << e.path();
        std::set<uint32_t> colours;
        for (size_t i = 0; i + 2 < img->pixels.size(); i += img->channels)
            colours.insert(img->pixels[i] << 16 | img->pixels[i + 1] << 8 | img->pixels[i + 2]);
        EXPECT_GT(colours.size(), 30u) << e.path() << " looks blank";
        ++pictures;
    }
    EXPECT_GE(pictures, 13 + 17) << "bounce.ray alone saves 18 frames";
    std::string renders = std::string(RS_SHARED_DIR) + "/scenes/original/renders/";
    for (const char* name : {"simple", "attrtest", "brush", "fog1", "marble"}) {
        auto ours = readImage((out / (std::string(name) + ".iff")).string());
        auto original = readImage(renders + name + ".png");
        ASSERT_TRUE(ours && original) << name;
        ASSERT_EQ(ours->width, original->width);
        uint64_t off = 0;
        for (size_t i = 0; i < ours->pixels.size(); i += 3)
            for (int k = 0; k < 3; ++k)
                if (std::abs(ours->pixels[i + k] - original->pixels[i + k]) > 1) {
                    ++off;
                    break;
                }
        double fraction = double(off) / (ours->width * ours->height);
        // marble has our own noise; only its background and colours agree (render_test checks
        // those).
        if (std::string(name) != "marble") {
            EXPECT_LE(fraction, 0.02) << name;
        }
    }
    fs::remove_all(out);
}

} // namespace
} // namespace rs
