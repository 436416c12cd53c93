// The Standard Procedural Databases (scenes/spd/, loading ../shared/data/nff/spd/) against their
// reference pictures (../shared/data/png/spd_ref_*.png, made by another renderer). Both are
// compared at 128×128 — ours rendered at 256×256 and averaged over 2×2 blocks, the 512×512
// reference over 4×4 — by RMSE on the 0..1 scale. The pictures differ in shading details
// (another renderer's lighting model), so the thresholds are loose; the same picture mirrored
// scores far worse on every database (MirroredSceneFails checks that for each).
#include "base/files.h"
#include "prerequisites.h"
#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

namespace rs {
namespace {

namespace fs = std::filesystem;

struct SpdCase {
    const char* name;
    double maxRmse;
};

class Spd : public ::testing::TestWithParam<SpdCase> {};

Image boxDownsample(const Image& in, uint32_t factor) {
    Image out = Image::blank(in.width / factor, in.height / factor);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            for (int c = 0; c < 3; ++c) {
                uint32_t sum = 0;
                for (uint32_t j = 0; j < factor; ++j)
                    for (uint32_t i = 0; i < factor; ++i)
                        sum += in.pixel(x * factor + i, y * factor + j)[c];
                out.pixel(x, y)[c] =
                    static_cast<uint8_t>((sum + factor * factor / 2) / (factor * factor));
            }
    return out;
}

TEST_P(Spd, RendersLikeTheReferencePicture) {
    std::string shared = test::sharedDir();
    if (shared.empty())
        RS_SKIP_MISSING("the shared reference directory " << RS_SHARED_DIR << " is absent");
    const SpdCase& c = GetParam();
    std::string script = std::string(RS_SOURCE_DIR) + "/scenes/spd/" + c.name + ".ray";
    auto text = readFile(script);
    ASSERT_TRUE(text) << text.error().message;
    std::string small = *text;
    size_t at = small.find("SETSCREEN 512 512");
    ASSERT_NE(at, std::string::npos);
    small.replace(at, 17, "SETSCREEN 256 256");
    std::string errors;
    auto file = test::compile(small, &errors, script);
    ASSERT_TRUE(file) << errors;
    Image ours = boxDownsample(test::render(*file), 2);
    auto reference = readImage(shared + "/data/png/spd_ref_" + c.name + ".png");
    ASSERT_TRUE(reference) << reference.error().message;
    ASSERT_EQ(reference->width, 512u);
    Image ref = boxDownsample(*reference, 4);
    auto rmse = [&](const Image& a) {
        double sum = 0;
        for (uint32_t y = 0; y < a.height; ++y)
            for (uint32_t x = 0; x < a.width; ++x)
                for (int k = 0; k < 3; ++k) {
                    double d = (a.pixel(x, y)[k] - ref.pixel(x, y)[k]) / 255.0;
                    sum += d * d;
                }
        return std::sqrt(sum / (a.width * a.height * 3));
    };
    double ok = rmse(ours);
    EXPECT_LE(ok, c.maxRmse) << c.name;
    // MirroredSceneFails: the same picture flipped left to right must be well past the limit,
    // or the threshold could not tell a wrong camera or handedness from a right one.
    Image mirrored = ours;
    for (uint32_t y = 0; y < ours.height; ++y)
        for (uint32_t x = 0; x < ours.width; ++x)
            for (int k = 0; k < 3; ++k)
                mirrored.pixel(x, y)[k] = ours.pixel(ours.width - 1 - x, y)[k];
    EXPECT_GT(rmse(mirrored), c.maxRmse * 1.5) << c.name << ": the threshold does not discriminate";
    std::printf("%s: RMSE %.4f (mirrored %.4f, limit %.3f)\n", c.name, ok, rmse(mirrored),
                c.maxRmse);
}

INSTANTIATE_TEST_SUITE_P(Databases, Spd,
                         ::testing::Values(SpdCase{"balls", 0.11}, SpdCase{"gears", 0.14},
                                           SpdCase{"mount", 0.07}, SpdCase{"rings", 0.13},
                                           SpdCase{"teapot", 0.07}, SpdCase{"tetra", 0.06},
                                           SpdCase{"tree", 0.06}),
                         [](const auto& test) { return std::string(test.param.name); });

} // namespace
} // namespace rs
