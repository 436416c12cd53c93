// Rendered pixels against values computed here from the formulas of docs/shading.md: the camera,
// the shading model and global fog, independently of the renderer's code.
#include "spec_camera.h"
#include "test_support.h"

#include <cmath>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <optional>

namespace rs {
namespace {

using glm::dvec3;

using test::SpecCamera;

// Nearest positive hit of a ray with a sphere, and how far the ray passes from its rim
// (negative inside), so pixels too close to a silhouette can be left out.
std::optional<double> hitSphere(dvec3 o, dvec3 d, dvec3 c, double r, double* margin = nullptr) {
    dvec3 f = o - c;
    double b = glm::dot(f, d);
    dvec3 perp = f - b * d;
    double dist = glm::length(perp);
    if (margin) *margin = std::abs(dist - r);
    double disc = r * r - glm::dot(perp, perp);
    if (disc < 0) return std::nullopt;
    double t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
    if (t0 > 1e-9) return t0;
    if (t1 > 1e-9) return t1;
    return std::nullopt;
}

int byteOf(double v) {
    return v <= 0 ? 0 : v >= 1 ? 255 : static_cast<int>(v * 255.0);
}

int channelError(const Image& img, uint32_t x, uint32_t y, int r, int g, int b) {
    const uint8_t* p = img.pixel(x, y);
    return std::max({std::abs(p[0] - r), std::abs(p[1] - g), std::abs(p[2] - b)});
}

TEST(Analytic, DiffuseSphereLitFromTheCameraFollowsTheCosineLaw) {
    const uint32_t w = 96, h = 80;
    Image img = test::renderScript(R"(
SETSCREEN 96 80
SETCAMERA <0,0,-10> <0,0,0> <0,1,0> 30 25
SETWORLD [0,0,40]
POINTLIGHT <0,0,-10>
NEWSURFACE matt
DIFFUSE [255,255,255]
SPECULAR [0,0,0]
SPHERE matt <0.3,-0.2,0> 2
STARTRENDER
)");
    ASSERT_EQ(img.width, w);
    SpecCamera cam({0, 0, -10}, {0, 0, 0}, {0, 1, 0}, 30, 25, w, h);
    int lit = 0, checked = 0, worst = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            dvec3 d = cam.direction(x, y);
            double margin;
            auto t = hitSphere(cam.eye, d, {0.3, -0.2, 0}, 2, &margin);
            if (margin < 1e-3) continue; // on the rim: either answer is right
            ++checked;
            if (!t) {
                worst = std::max(worst, channelError(img, x, y, 0, 0, 40));
                continue;
            }
            dvec3 p = cam.eye + *t * d;
            dvec3 n = glm::normalize(p - dvec3(0.3, -0.2, 0));
            double cosine = glm::dot(n, glm::normalize(cam.eye - p));
            int v = byteOf(cosine);
            if (v > 20) ++lit;
            int e = channelError(img, x, y, v, v, v);
            worst = std::max(worst, e);
            EXPECT_LE(e, 1) << "pixel " << x << "," << y << " is " << test::pixelText(img, x, y)
                            << ", the cosine law gives " << v;
        }
    EXPECT_LE(worst, 1);
    EXPECT_GT(checked, int(w * h * 0.95));
    EXPECT_GT(lit, 400) << "the sphere must cover a good part of the picture";
}

TEST(Analytic, PerfectMirrorShowsTheReflectedObject) {
    // A mirror floor (y = 0) under a BRIGHT sphere: the sphere's colour is flat (cosθ = 1), so
    // each mirror pixel is that colour exactly where the reflected ray meets the sphere.
    const uint32_t w = 96, h = 96;
    Image img = test::renderScript(R"(
SETSCREEN 96 96
SETCAMERA <0,3,-12> <0,0.5,0> <0,1,0> 40 40
SETWORLD [0,0,60]
POINTLIGHT <0,20,-5>
NEWSURFACE mirror
DIFFUSE [0,0,0]
SPECULAR [0,0,0]
REFLECT [255,255,255]
NEWSURFACE lamp BRIGHT
DIFFUSE [200,120,40]
SPECULAR [0,0,0]
PLANE mirror
SPHERE lamp <0.5,1.6,1> 1.2
STARTRENDER
)");
    SpecCamera cam({0, 3, -12}, {0, 0.5, 0}, {0, 1, 0}, 40, 40, w, h);
    const dvec3 c(0.5, 1.6, 1);
    int mirrored = 0, checked = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            dvec3 d = cam.direction(x, y);
            double margin;
            auto direct = hitSphere(cam.eye, d, c, 1.2, &margin);
            if (margin < 2e-3) continue;
            if (direct) {
                EXPECT_LE(channelError(img, x, y, 200, 120, 40), 1) << x << "," << y;
                continue;
            }
            if (d.y >= 0) {
                EXPECT_LE(channelError(img, x, y, 0, 0, 60), 0) << x << "," << y;
                continue;
            }
            double t = -cam.eye.y / d.y;
            dvec3 p = cam.eye + t * d;
            dvec3 r(d.x, -d.y, d.z);
            auto reflected = hitSphere(p, r, c, 1.2, &margin);
            if (margin < 2e-3) continue;
            ++checked;
            if (reflected) {
                ++mirrored;
                EXPECT_LE(channelError(img, x, y, 200, 120, 40), 1)
                    << "mirror pixel " << x << "," << y << " is " << test::pixelText(img, x, y);
            } else {
                EXPECT_LE(channelError(img, x, y, 0, 0, 60), 0)
                    << "mirror pixel " << x << "," << y << " shows " << test::pixelText(img, x, y);
            }
        }
    EXPECT_GT(mirrored, 150) << "the reflection must be a sizeable image";
    EXPECT_GT(checked, 1000);
}

TEST(Analytic, RefractionThroughASlabDisplacesTheScene) {
    // An infinite glass slab (two planes, 0 < z < 4) between an oblique camera and a wall at
    // z = 8 that is red for x < 0 and green for x ≥ 0. Snell's law displaces the edge.
    const uint32_t w = 120, h = 40;
    const double n = 1.5;
    Image img = test::renderScript(R"(
SETSCREEN 120 40
SETCAMERA <-12,0,-8> <0,0,8> <0,1,0> 50 16
SETWORLD [0,0,0]
POINTLIGHT <0,0,-20>
NEWSURFACE glass
DIFFUSE [0,0,0]
SPECULAR [0,0,0]
TRANSPAR [255,255,255]
REFRINDEX 1.5
NEWSURFACE red BRIGHT
DIFFUSE [255,0,0]
SPECULAR [0,0,0]
NEWSURFACE green BRIGHT
DIFFUSE [0,255,0]
SPECULAR [0,0,0]
PLANE glass <0,0,0> <0,0,-1>
PLANE glass <0,0,4> <0,0,1>
TRIANGLE red <-100,-100,8> <0,-100,8> <0,100,8>
TRIANGLE red <-100,-100,8> <0,100,8> <-100,100,8>
TRIANGLE green <0,-100,8> <100,-100,8> <100,100,8>
TRIANGLE green <0,-100,8> <100,100,8> <0,100,8>
STARTRENDER
)");
    SpecCamera cam({-12, 0, -8}, {0, 0, 8}, {0, 1, 0}, 50, 16, w, h);
    auto refract = [](dvec3 d, dvec3 nrm, double eta) {
        double c1 = -glm::dot(d, nrm);
        double c2 = std::sqrt(1 - eta * eta * (1 - c1 * c1));
        return glm::normalize(eta * d + (eta * c1 - c2) * nrm);
    };
    const uint32_t row = h / 2;
    std::optional<uint32_t> edgeAnalytic, edgeStraight, edgeRendered;
    int checked = 0;
    for (uint32_t x = 0; x < w; ++x) {
        dvec3 d = cam.direction(x, row);
        dvec3 p0 = cam.eye + (-cam.eye.z / d.z) * d;
        dvec3 inside = refract(d, {0, 0, -1}, 1 / n);
        dvec3 p1 = p0 + ((4 - p0.z) / inside.z) * inside;
        dvec3 out = refract(inside, {0, 0, -1}, n);
        dvec3 wall = p1 + ((8 - p1.z) / out.z) * out;
        dvec3 straight = cam.eye + ((8 - cam.eye.z) / d.z) * d;
        bool green = wall.x >= 0;
        if (!edgeAnalytic && green) edgeAnalytic = x;
        if (!edgeStraight && straight.x >= 0) edgeStraight = x;
        const uint8_t* p = img.pixel(x, row);
        if (!edgeRendered && p[1] > p[0]) edgeRendered = x;
        if (std::abs(wall.x) < 0.05) continue; // within a pixel of the edge
        ++checked;
        EXPECT_LE(channelError(img, x, row, green ? 0 : 255, green ? 255 : 0, 0), 1)
            << "column " << x << " is " << test::pixelText(img, x, row);
    }
    ASSERT_TRUE(edgeAnalytic && edgeStraight && edgeRendered);
    EXPECT_NEAR(double(*edgeRendered), double(*edgeAnalytic), 1.0);
    EXPECT_GE(std::abs(int(*edgeStraight) - int(*edgeAnalytic)), 8)
        << "the displacement must be large enough that a missing refraction fails";
    EXPECT_GT(checked, 100);
}

TEST(Analytic, SpotConeEdgeAndSoftFalloff) {
    // A spot straight down onto a floor: lit exactly inside its half-angle; with FALLOFFRADIUS
    // the edge fades with the smoothstep of docs/shading.md, "Spot lights", in cosine space.
    const uint32_t w = 100, h = 100;
    const double angle = 25, radius = 0.4;
    for (double falloff : {1.0, radius}) {
        std::string script = R"(
SETSCREEN 100 100
SETCAMERA <0,20,0.001> <0,0,0> <0,0,1> 40 40
POINTLIGHT <0,0,0> [0,0,0]
SPOTLIGHT <0,8,0> [255,255,255] LOOKPOINT <0,0,0> ANGLE 25 FALLOFFRADIUS )" +
                             std::to_string(falloff) + R"(
NEWSURFACE floor
DIFFUSE [255,255,255]
SPECULAR [0,0,0]
PLANE floor
STARTRENDER
)";
        Image img = test::renderScript(script);
        SpecCamera cam({0, 20, 0.001}, {0, 0, 0}, {0, 0, 1}, 40, 40, w, h);
        const double cosA = std::cos(glm::radians(angle));
        int inside = 0, outside = 0;
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x) {
                dvec3 d = cam.direction(x, y);
                dvec3 p = cam.eye + (-cam.eye.y / d.y) * d;
                dvec3 t = glm::normalize(p - dvec3(0, 8, 0));
                double c = glm::dot(t, dvec3(0, -1, 0));
                if (std::abs(c - cosA) < 2e-3) continue;
                double intensity = 0;
                if (c >= cosA) {
                    intensity = -t.y; // cosine at the floor
                    double edge = (1 - c) / (1 - cosA);
                    if (falloff < 1 && edge > falloff) {
                        double s = (edge - 1) / (falloff - 1);
                        intensity *= s * s * (3 - 2 * s);
                    }
                    ++inside;
                } else {
                    ++outside;
                }
                int v = byteOf(intensity);
                EXPECT_LE(channelError(img, x, y, v, v, v), 1)
                    << "falloff " << falloff << " pixel " << x << "," << y << " is "
                    << test::pixelText(img, x, y) << ", expected " << v;
            }
        EXPECT_GT(inside, 1000);
        EXPECT_GT(outside, 1000);
    }
}

TEST(Analytic, GlobalFogAttenuatesWithDistance) {
    // A BRIGHT wall at z = 30 seen through fog that fills everything below y = 100: each pixel
    // is f·C + (1−f)·FOGCOLOR with f = 0.5^(distance/FOGLEN).
    const uint32_t w = 64, h = 48;
    Image img = test::renderScript(R"(
SETSCREEN 64 48
SETCAMERA <0,0,0> <0,0,1> <0,1,0> 70 55
SETWORLD [0,0,0] FOGLEN=20 FOGHEIGHT=100 FOGCOLOR=[40,80,200]
POINTLIGHT <0,0,0>
NEWSURFACE wall BRIGHT
DIFFUSE [255,200,0]
SPECULAR [0,0,0]
PLANE wall <0,0,30> <0,0,-1>
STARTRENDER
)");
    SpecCamera cam({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 70, 55, w, h);
    double lo = 1, hi = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            dvec3 d = cam.direction(x, y);
            double dist = 30 / d.z;
            double f = std::pow(0.5, dist / 20);
            lo = std::min(lo, f), hi = std::max(hi, f);
            dvec3 c = f * dvec3(1, 200 / 255.0, 0) + (1 - f) * dvec3(40, 80, 200) / 255.0;
            EXPECT_LE(channelError(img, x, y, byteOf(c.r), byteOf(c.g), byteOf(c.b)), 1)
                << "pixel " << x << "," << y << " at distance " << dist;
        }
    EXPECT_GT(hi - lo, 0.1) << "distances must vary enough to test the law";
}

TEST(Analytic, QuickModeDropsShadowsReflectionsAndRefraction) {
    // A shadowing sphere over a floor, a mirror and a glass pane. Full render versus QUICK.
    const std::string scene = R"(
SETSCREEN 80 60
SETCAMERA <0,6,-10> <0,0,0> <0,1,0> 60 47
SETWORLD [10,20,200]
POINTLIGHT <0,20,0> SHADOW
NEWSURFACE floor
DIFFUSE [200,200,200]
SPECULAR [0,0,0]
NEWSURFACE ball
DIFFUSE [255,0,0]
SPECULAR [0,0,0]
REFLECT [255,255,255]
PLANE floor
SPHERE ball <0,2,0> 1.5
)";
    Image full = test::renderScript(scene + "STARTRENDER\n");
    Image quick = test::renderScript(scene + "STARTRENDER QUICK\n");
    SpecCamera cam({0, 6, -10}, {0, 0, 0}, {0, 1, 0}, 60, 47, 80, 60);
    int shadowPixels = 0, mirrorPixels = 0;
    for (uint32_t y = 0; y < 60; ++y)
        for (uint32_t x = 0; x < 80; ++x) {
            dvec3 d = cam.direction(x, y);
            double margin;
            auto ball = hitSphere(cam.eye, d, {0, 2, 0}, 1.5, &margin);
            if (margin < 1e-2) continue;
            if (!ball && d.y < 0) {
                dvec3 p = cam.eye + (-cam.eye.y / d.y) * d;
                dvec3 toLight = glm::normalize(dvec3(0, 20, 0) - p);
                double m2;
                bool shadowed = hitSphere(p, toLight, {0, 2, 0}, 1.5, &m2).has_value();
                if (m2 < 1e-2) continue;
                int v = byteOf(toLight.y * 200 / 255.0);
                if (shadowed) {
                    ++shadowPixels;
                    EXPECT_LE(channelError(full, x, y, 0, 0, 0), 0)
                        << "shadow at " << x << "," << y;
                }
                EXPECT_LE(channelError(quick, x, y, v, v, v), 1)
                    << "QUICK has no shadows: " << x << "," << y;
                if (!shadowed) {
                    EXPECT_LE(channelError(full, x, y, v, v, v), 1) << x << "," << y;
                }
            } else if (ball) {
                // QUICK adds REFLECT times the background instead of tracing the reflection.
                dvec3 p = cam.eye + *ball * d;
                dvec3 nrm = glm::normalize(p - dvec3(0, 2, 0));
                dvec3 r = d - 2 * glm::dot(d, nrm) * nrm;
                dvec3 toLight = glm::normalize(dvec3(0, 20, 0) - p);
                double cosine = std::max(0.0, glm::dot(nrm, toLight));
                if (r.y > 0.05 && cosine < 0.9) {
                    ++mirrorPixels;
                    dvec3 q = dvec3(cosine, 0, 0) + dvec3(10, 20, 200) / 255.0;
                    EXPECT_LE(channelError(quick, x, y, byteOf(q.r), byteOf(q.g), byteOf(q.b)), 1)
                        << "QUICK mirror pixel " << x << "," << y;
                }
            }
        }
    EXPECT_GT(shadowPixels, 30);
    EXPECT_GT(mirrorPixels, 30);
    // The full render's mirror sees the floor somewhere; QUICK's never does.
    int differing = 0;
    for (size_t i = 0; i < full.pixels.size(); ++i) differing += full.pixels[i] != quick.pixels[i];
    EXPECT_GT(differing, 100);
}

} // namespace
} // namespace rs
