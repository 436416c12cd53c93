// A scene moved far from the origin, or shrunk and moved, renders the picture it renders at the
// origin, until float precision runs out (docs/accuracy.md charts how far). A mirror sphere, a
// glass sphere, a checker floor and one shadowing light: reflections, refraction and shadows
// all start rays from hit points, whose offsets must follow the hit points' rounding, not the
// coordinates' magnitude.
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

// The scene with every position p at offset + scale·p and every length scaled. With
// `quantizeAt`, the scene stays at the origin but its positions move as rounding them to float
// at that offset and scale would move them.
std::string placedScene(double offset, double scale, double quantizeAt = 0, double qscale = 1) {
    auto q = [&](double v) {
        if (quantizeAt == 0) return offset + scale * v;
        float f = static_cast<float>(quantizeAt + qscale * v);
        return (double(f) - quantizeAt) / qscale;
    };
    auto point = [&](double x, double y, double z) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "<%.17g,%.17g,%.17g>", q(x), q(y), q(z));
        return std::string(buf);
    };
    auto length = [&](double v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", scale * v);
        return std::string(buf);
    };
    return "SETSCREEN 160 120\nSETCAMERA " + point(-6, 2.5, -7) + " " + point(0, 0.8, 0) +
           " <0,1,0> 50 38.5\nSETWORLD [40,60,140] [30,30,30]\nPOINTLIGHT " + point(-30, 50, -20) +
           " [255,255,255] SHADOW\n"
           "NEWSURFACE floor\nDIFFUSE [180,40,30]\nSPECULAR [0,0,0]\n"
           "NEWSURFACE mirror\nDIFFUSE [20,20,20]\nREFLECT [230,230,230]\nSPECULAR "
           "[255,255,255]\nREFEXP 80\n"
           "NEWSURFACE glass\nDIFFUSE [0,0,0]\nTRANSPAR [230,240,230]\nREFRINDEX 1.5\n"
           "SPECULAR [255,255,255]\nREFEXP 60\n"
           "PLANE floor " +
           point(0, 0, 0) + " <0,1,0>\nSPHERE mirror " + point(0, 1.2, 0) + " " + length(1.2) +
           "\nSPHERE glass " + point(-2.2, 0.7, -1.6) + " " + length(0.7) + "\nSTARTRENDER\n";
}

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
