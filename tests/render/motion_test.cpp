// Actors in pictures: where a moved sphere appears, how a moving one smears over the shutter,
// and that cameras, lights and textures follow their actors like geometry does.
#include "render/renderer.h"
#include "spec_camera.h"
#include "test_support.h"

#include <cmath>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace rs {
namespace {

using glm::dvec3;

Image renderAt(const std::string& script, std::optional<double> from = {},
               std::optional<double> to = {}, render::RenderStats* stats = nullptr) {
    std::string errors;
    auto file = test::compile(script, &errors);
    EXPECT_TRUE(file) << errors;
    if (!file) return {};
    render::RenderOptions options;
    options.timeFrom = from;
    options.timeTo = to;
    return render::renderJob(file->root(), 0, options, stats);
}

// Where the camera of docs/shading.md puts a point: camera coordinates (x right, y up from the
// bottom).
glm::dvec2 project(dvec3 eye, dvec3 look, dvec3 up, double fx, double fy, int w, int h, dvec3 p) {
    return test::SpecCamera(eye, look, up, fx, fy, w, h).project(p);
}

const char* kMover = R"(
SETSCREEN 120 90
SETCAMERA <0,1,-20> <0,1,0> <0,1,0> 40 30
POINTLIGHT <0,0,-30>
NEWSURFACE white BRIGHT
DIFFUSE [255,255,255]
SPECULAR [0,0,0]
NEWACTOR mover <0,0,0>
POSITION 0 10 <4,2,1>
SPHERE white <0,0,0> 0.4 ACTOR mover
STARTRENDER
)";

TEST(Actors, ASphereIsWhereItsActorPutsIt) {
    for (double t : {0.0, 2.5, 7.0, 12.0}) {
        Image img = renderAt(kMover, t);
        double sx = 0, sy = 0, n = 0;
        for (uint32_t y = 0; y < img.height; ++y)
            for (uint32_t x = 0; x < img.width; ++x)
                if (img.pixel(x, y)[0] > 128) sx += x, sy += img.height - 1 - y, ++n;
        ASSERT_GT(n, 10) << "t = " << t;
        double u = std::min(t, 10.0) / 10.0;
        dvec3 centre = u * dvec3(4, 2, 1); // the actor's change since time 0 moves the sphere
        glm::dvec2 p = project({0, 1, -20}, {0, 1, 0}, {0, 1, 0}, 40, 30, 120, 90, centre);
        EXPECT_NEAR(sx / n, p.x, 0.5) << "t = " << t;
        EXPECT_NEAR(sy / n, p.y, 0.5) << "t = " << t;
    }
}

TEST(MotionBlur, ASphereMovingSidewaysSmearsOverItsPath) {
    // A white sphere crossing from x = -3 to x = 3 during the shutter [0, 1], 64 time samples
    // (DISTRIB 8) at even steps from FROM to TO.
    const std::string scene = R"(
SETSCREEN 160 40
SETCAMERA <0,0,-30> <0,0,0> <0,1,0> 30 7.5
POINTLIGHT <0,0,-50>
NEWSURFACE white BRIGHT
DIFFUSE [255,255,255]
SPECULAR [0,0,0]
NEWACTOR slide <-3,0,0>
POSITION 0 1 <3,0,0>
SPHERE white <-3,0,0> 1 ACTOR slide
DISTRIB 8
STARTRENDER FROM 0 TO 1
)";
    render::RenderStats stats;
    Image img = renderAt(scene, {}, {}, &stats);
    const int w = 160, h = 40, row = 20;
    const dvec3 eye(0, 0, -30);
    const test::SpecCamera camera(eye, dvec3(0, 0, 0), dvec3(0, 1, 0), 30, 7.5, w, h);
    int lit = 0;
    for (int x = 0; x < w; ++x) {
        // The pixel's ray against the sphere at each of the 64 times.
        dvec3 ray = camera.direction(x, row);
        int hits = 0;
        for (int k = 0; k < 64; ++k) {
            dvec3 c(-3 + 6.0 * k / 63, 0, 0);
            dvec3 f = eye - c;
            double b = glm::dot(f, ray);
            double disc = 1 - glm::dot(f - b * ray, f - b * ray);
            hits += disc > 0;
        }
        int expected = static_cast<int>(float(hits) / 64.0f * 255.0f);
        int got = img.pixel(x, row)[0];
        lit += got > 0;
        EXPECT_NEAR(got, expected, 1)
            << "column " << x << ": " << hits << " of 64 samples see the sphere";
    }
    // The smear spans the path plus the sphere's width: from x = -4 to 4 on the screen.
    glm::dvec2 left = project(eye, {0, 0, 0}, {0, 1, 0}, 30, 7.5, w, h, {-4, 0, 0});
    glm::dvec2 right = project(eye, {0, 0, 0}, {0, 1, 0}, 30, 7.5, w, h, {4, 0, 0});
    EXPECT_NEAR(lit, right.x - left.x, 3.0);
    EXPECT_EQ(stats.rays.primary, uint64_t{w} * h * 64) << "every pixel sampled at 64 times";
}

TEST(MotionBlur, NothingMovingMeansOneSampleAPixel) {
    render::RenderStats stats;
    renderAt(
        "SETSCREEN 20 10\nNEWSURFACE s\nSPHERE s <0,0,0> 1\nDISTRIB 4\nSTARTRENDER FROM 0 TO 1\n",
        {}, {}, &stats);
    EXPECT_EQ(stats.rays.primary, 200u);
}

int maxDifference(const Image& a, const Image& b) {
    int worst = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
    return worst;
}

TEST(Actors, CameraLightAndTextureFollowTheirActors) {
    const std::string common =
        "SETSCREEN 64 48\nSETWORLD [10,10,30] [20,20,20]\nNEWSURFACE floor\nDIFFUSE [200,200,200]\n"
        "NEWSURFACE ball\nDIFFUSE [220,80,40]\n";
    // Everything bound to one actor that moves by <1,0,2> over [0,4]; at t = 4 it must look as if
    // it had been placed there.
    std::string moved = common +
                        "NEWACTOR a\nPOSITION 0 4 <1,0,2>\n"
                        "SETCAMERA <0,3,-8> <0,0.5,0> <0,1,0> 50 38 POSACTOR a VIEWACTOR a\n"
                        "POINTLIGHT <-3,5,-3> SHADOW ACTOR a\n"
                        "NEWSURFACE tex\nDIFFUSE [240,240,240]\nIMTEXTURE checker.itx "
                        "<0.01,0.01,0.01> <0,0,0> <0.4,0.4,0.4> 30 30 200 ACTOR a\n"
                        "PLANE floor\nSPHERE tex <0,1,0> 1 ACTOR a\nSTARTRENDER\n";
    std::string placed = common +
                         "SETCAMERA <1,3,-6> <1,0.5,2> <0,1,0> 50 38\nPOINTLIGHT <-2,5,-1> SHADOW\n"
                         "NEWSURFACE tex\nDIFFUSE [240,240,240]\nIMTEXTURE checker.itx "
                         "<1.01,0.01,2.01> <0,0,0> <0.4,0.4,0.4> 30 30 200\n"
                         "PLANE floor\nSPHERE tex <1,1,2> 1\nSTARTRENDER\n";
    Image a = renderAt(moved, 4.0), b = renderAt(placed);
    EXPECT_LE(maxDifference(a, b), 2);
    // The same texture not bound to the actor stays where it was: the sphere moves through it.
    std::string slipping = moved;
    slipping.replace(slipping.find(" ACTOR a\nPLANE"), 8, "");
    EXPECT_GT(maxDifference(renderAt(slipping, 4.0), b), 60);
}

} // namespace
} // namespace rs
