// Our scenes against pictures committed beside this test (tests/golden/, each one looked at when
// it was made), and the original RayStorm's own renders of its scripts where our features
// cover them. Metric: per-channel error on 0..255.
#include <filesystem>

#include <gtest/gtest.h>

#include "base/files.h"
#include "image/compare.h"
#include "test_support.h"

namespace rs {
namespace {

namespace fs = std::filesystem;

Image renderFile(const std::string& path) {
    auto text = readFile(path);
    EXPECT_TRUE(text) << path;
    if (!text) return {};
    std::string errors;
    auto file = test::compile(*text, &errors, fs::path(path).filename().string());
    EXPECT_TRUE(file) << errors;
    if (!file) return {};
    return test::render(*file);
}

class Golden : public ::testing::TestWithParam<std::string> {};

// Rendering is deterministic and built with -ffp-contract=off, so on any x86-64 the pixels are
// expected to be identical; the threshold only leaves room for a libm that rounds one
// function differently: RMSE at most 0.5 and no channel off by more than 8.
TEST_P(Golden, SceneMatchesItsReferencePicture) {
    std::string name = GetParam();
    Image ours = renderFile(std::string(RS_SOURCE_DIR) + "/scenes/" + name + ".ray");
    auto reference = readImage(std::string(RS_SOURCE_DIR) + "/tests/golden/" + name + ".png");
    ASSERT_TRUE(reference) << reference.error().message;
    auto diff = compareImages(ours, *reference);
    ASSERT_TRUE(diff) << diff.error().message;
    EXPECT_LE(diff->rmse, 0.5) << describe(*diff);
    EXPECT_LE(diff->maxError, 8) << describe(*diff);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::Values("simple", "glass", "spotlights", "fog"));

TEST(Golden, EveryOwnSceneHasAReference) {
    for (const auto& e : fs::directory_iterator(std::string(RS_SOURCE_DIR) + "/scenes")) {
        if (e.path().extension() != ".ray") continue;
        fs::path ref = fs::path(RS_SOURCE_DIR) / "tests/golden" / (e.path().stem().string() + ".png");
        EXPECT_TRUE(fs::exists(ref)) << "no reference picture for " << e.path();
    }
}

// The original renderer's pictures of its own scripts (../shared/scenes/original/renders),
// from the command stream in each NAME.cmds. fog1 uses only what this toolchain renders.
TEST(Original, Fog1MatchesTheOriginalRender) {
    std::string shared = test::sharedDir();
    if (shared.empty()) GTEST_SKIP() << "the shared reference directory " << RS_SHARED_DIR << " is absent";
    for (const char* suffix : {"", "_hires"}) {
        std::string base = shared + "/scenes/original/renders/fog1";
        auto cmds = readFile(base + ".cmds");
        ASSERT_TRUE(cmds);
        std::string script = *cmds;
        if (std::string(suffix) == "_hires") {
            // The hires picture is the same stream at four times the resolution.
            size_t at = script.find("SETSCREEN 160 128");
            ASSERT_NE(at, std::string::npos);
            script.replace(at, 17, "SETSCREEN 640 512");
        }
        std::string errors;
        auto file = test::compile(script, &errors, "fog1.cmds");
        ASSERT_TRUE(file) << errors;
        Image ours = test::render(*file);
        auto original = readImage(base + suffix + ".png");
        ASSERT_TRUE(original);
        auto diff = compareImages(ours, *original);
        ASSERT_TRUE(diff);
        // Same formulas: a few pixels round to the next byte, and a few on a sphere's rim fall
        // on the other side (the original intersects in single precision, we in double).
        // Nothing else may differ.
        uint64_t off = 0;
        for (uint32_t y = 0; y < ours.height; ++y)
            for (uint32_t x = 0; x < ours.width; ++x)
                for (int c = 0; c < 3; ++c)
                    if (std::abs(ours.pixel(x, y)[c] - original->pixel(x, y)[c]) > 1) {
                        ++off;
                        break;
                    }
        EXPECT_LE(double(off) / diff->pixelCount, 0.0005) << suffix << ": " << describe(*diff);
        EXPECT_LE(diff->rmse, 0.5) << suffix << ": " << describe(*diff);
    }
}

} // namespace
} // namespace rs
