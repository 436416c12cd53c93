// A scene moved far from the origin, or shrunk and moved, renders the picture it renders at the
// origin, until float precision runs out (docs/accuracy.md charts how far). A mirror sphere, a
// glass sphere, a floor and one shadowing light (bench/accuracy/stability_scene.h, which the
// chart renders too): reflections, refraction and shadows all start rays from hit points, whose
// offsets must follow the hit points' rounding, not the coordinates' magnitude.
#include "bench/accuracy/stability_scene.h"
#include "image/compare.h"
#include "render/renderer.h"
#include "test_support.h"

#include <cstdio>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <optional>
#include <string>

namespace rs {
namespace {

using bench::placedScene;

// The scene rendered, or nothing where its positions no longer make a scene (at 10^7 shrunk,
// the camera's eye and look-at point round to the same float).
std::optional<Image> renderScript(const std::string& script) {
    std::string errors;
    auto file = test::compile(script, &errors);
    if (!file) return std::nullopt;
    return test::render(*file);
}

Image renderPlaced(double offset, double scale) {
    auto image = renderScript(placedScene(offset, scale));
    EXPECT_TRUE(image) << "offset " << offset << " scale " << scale;
    return image ? *image : Image{};
}

// PSNR (99 dB for identical pictures) against the scene at the origin.
std::optional<double> psnrOf(const std::optional<Image>& image) {
    static const Image origin = renderPlaced(0, 1);
    if (!image) return std::nullopt;
    auto d = compareImages(*image, origin);
    if (!d) return std::nullopt;
    return std::min(d->psnr, 99.0);
}

double psnrAgainstOrigin(double offset, double scale) {
    return psnrOf(renderScript(placedScene(offset, scale))).value_or(0.0);
}

// The best any renderer could do once the scene's positions are floats at that offset: the
// scene rendered at the origin with its positions moved as float rounding at the offset moves
// them.
double floatLimit(double offset, double scale) {
    return psnrOf(renderScript(placedScene(0, 1, offset, scale))).value_or(0.0);
}

TEST(Stability, ScaledScenesRenderTheSamePicture) {
    // Float keeps relative precision, and every tolerance follows the scene's own scale.
    EXPECT_GE(psnrAgainstOrigin(0, 1000), 99.0);
    EXPECT_GE(psnrAgainstOrigin(0, 0.001), 99.0);
    EXPECT_GE(psnrAgainstOrigin(0, 0.01), 99.0);
}

TEST(Stability, MovedScenesStayNearWhatFloatPositionsAllow) {
    // Measured at 48.9, 39.4, 31.1 and 24.0 dB, and for the shrunk scene at 10^2 and 10^3 39.6
    // and 31.1 dB. With offsets of 64 float epsilons of the hit point's coordinates, as before
    // (the original's, which also counted the ray's origin and length, were larger still), the
    // same scene gave 45.3, 34.6, 25.6 and 22.4 dB, and 34.7 and 25.6 dB.
    EXPECT_GE(psnrAgainstOrigin(1e3, 1), 47.0);
    EXPECT_GE(psnrAgainstOrigin(1e4, 1), 37.5);
    EXPECT_GE(psnrAgainstOrigin(1e5, 1), 29.5);
    EXPECT_GE(psnrAgainstOrigin(1e6, 1), 22.5);
    EXPECT_GE(psnrAgainstOrigin(1e2, 0.01), 37.5);
    EXPECT_GE(psnrAgainstOrigin(1e3, 0.01), 29.5);
    // Far out the positions themselves have lost the detail: within 8 dB of the best that float
    // positions allow.
    for (auto [offset, scale] : {std::pair{1e5, 1.0}, {1e6, 1.0}, {1e4, 0.01}})
        EXPECT_GE(psnrAgainstOrigin(offset, scale), floatLimit(offset, scale) - 8.0)
            << "offset " << offset << " scale " << scale;
}

// The figures docs/accuracy.md charts (printed, not checked).
TEST(Stability, Table) {
    for (double scale : {1.0, 0.01})
        for (double offset : {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7})
            std::printf("scale %g offset %g: %.1f dB, float positions allow %.1f dB\n", scale,
                        offset, psnrAgainstOrigin(offset, scale), floatLimit(offset, scale));
}

} // namespace
} // namespace rs
