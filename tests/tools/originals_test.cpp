// The 24 original example scripts (and the two Scenario ones), unmodified, through rsc: every
// one prints its command stream; those whose features and files exist compile to a scene file;
// the others fail with a located error that names what is missing.
#include <sys/wait.h>

#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "base/files.h"

namespace rs {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    int status;
    std::string err;
};

Outcome runRsc(const std::string& args) {
    std::string errFile = (fs::temp_directory_path() / ("rs_orig_err_" + std::to_string(getpid()))).string();
    int raw = std::system((std::string(RSC_PATH) + " " + args + " >/dev/null 2>" + errFile).c_str());
    Outcome o{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(errFile).ok() ? *readFile(errFile) : ""};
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
    if (dir.empty()) GTEST_SKIP() << "the original scripts (" << RS_SHARED_DIR << "/scenes/original/arexx) are absent";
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
    if (dir.empty()) GTEST_SKIP() << "the original scripts are absent";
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

} // namespace
} // namespace rs
