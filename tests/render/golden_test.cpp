// Our scenes against pictures committed beside this test (tests/golden/, each one looked at when
// it was made). Metric: per-channel error on 0..255.
#include "base/files.h"
#include "image/compare.h"
#include "test_support.h"

#include <filesystem>
#include <gtest/gtest.h>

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

INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         ::testing::Values("simple", "glass", "spotlights", "fog", "softshadow",
                                           "dof"));

TEST(Golden, EveryOwnSceneHasAReference) {
    for (const auto& e : fs::directory_iterator(std::string(RS_SOURCE_DIR) + "/scenes")) {
        if (e.path().extension() != ".ray") continue;
        fs::path ref =
            fs::path(RS_SOURCE_DIR) / "tests/golden" / (e.path().stem().string() + ".png");
        EXPECT_TRUE(fs::exists(ref)) << "no reference picture for " << e.path();
    }
}

} // namespace
} // namespace rs
