// The short paths the renderer takes where the scene file allows them (opaque surfaces that
// block shadow rays at once, the cone of an area light that holds nothing) give exactly the
// pixels of the general path. Random scenes put primitives at every distance from the lights'
// cones, and surfaces of every kind on them.
#include "render/geometry.h"
#include "render/renderer.h"
#include "test_support.h"

#include <cstdio>
#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <random>
#include <string>

namespace rs {
namespace {

std::string vec(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "<%.4f,%.4f,%.4f>", v.x, v.y, v.z);
    return buf;
}

// Surfaces: matt, glossy, glass, a checker with no filter (opaque), a checker with a filter
// (transmits), a bumpy one; lights: area lights of several sizes, with and without fall-off,
// a spot light, a point light.
std::string randomScene(std::mt19937& rng, int softShadow, bool triangles,
                        const std::string& startRender = "STARTRENDER") {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), size(0.1f, 0.9f);
    std::string s = "SETSCREEN 48 36\nSETCAMERA <0,3,-9> <0,0.5,0> <0,1,0> 55 42\n"
                    "SETWORLD [20,30,60] [30,30,30] RANDJIT\n";
    s += "POINTLIGHT <-5,8,-4> [230,220,200] SIZE 1.5 SHADOW\n";
    s += "POINTLIGHT <6,5,-2> [90,90,140] SIZE 0.3 SHADOW FALLOFF 30\n";
    s += "SPOTLIGHT <0,9,0> [120,120,100] LOOKPOINT <0,0,0> ANGLE 30 SIZE 1 SHADOW\n";
    s += "POINTLIGHT <2,4,-6> [60,60,60] SHADOW\n";
    s += "DISTRIB SOFTSHADOW " + std::to_string(softShadow) + "\nANTIALIAS 2\n";
    s += "NEWSURFACE matt\nDIFFUSE [200,80,60]\nSPECULAR [0,0,0]\n";
    s += "NEWSURFACE glossy\nDIFFUSE [60,160,220]\nREFLECT [80,80,80]\nREFEXP 30\n";
    s += "NEWSURFACE glass\nDIFFUSE [0,0,0]\nTRANSPAR [200,220,200]\nREFRINDEX 1.4\n";
    s += "NEWSURFACE board\nDIFFUSE [200,200,190]\n"
         "IMTEXTURE checker.itx <0,0,0> <0,0,0> <1,1,1> 30 30 30\n";
    s += "NEWSURFACE lace\nDIFFUSE [200,200,190]\n"
         "IMTEXTURE checker.itx <0,0,0> <0,0,0> <0.5,0.5,0.5> 30 30 30 0 0 0 180 180 180\n";
    s += "NEWSURFACE bumpy\nDIFFUSE [180,180,60]\nIMTEXTURE bump.itx <0,0,0> <0,0,0> "
         "<0.3,0.3,0.3> 1 1 1\n";
    const char* names[] = {"matt", "glossy", "glass", "board", "lace", "bumpy"};
    auto name = [&] { return std::string(names[rng() % 6]); };
    s += "PLANE board <0,0,0> <0,1,0>\n";
    s += "PLANE " + name() + " <0,0,6> <0,0,-1>\n";
    for (int i = 0; i < 7; ++i) {
        glm::vec3 c(3.0f * u(rng), 0.4f + 1.5f * (u(rng) + 1.0f), 3.0f * u(rng));
        s += "SPHERE " + name() + " " + vec(c) + " " + std::to_string(size(rng)) + "\n";
    }
    if (triangles)
        for (int i = 0; i < 6; ++i) {
            glm::vec3 a(3.0f * u(rng), 2.0f + 2.0f * u(rng), 3.0f * u(rng));
            glm::vec3 b = a + glm::vec3(u(rng), u(rng), u(rng)),
                      c = a + glm::vec3(u(rng), u(rng), u(rng));
            s += "TRIANGLE " + name() + " " + vec(a) + " " + vec(b) + " " + vec(c) + "\n";
        }
    return s + startRender + "\n";
}

void expectSamePicture(const std::string& script) {
    std::string errors;
    auto file = test::compile(script, &errors);
    ASSERT_TRUE(file) << errors;
    render::RenderOptions options;
    render::RenderStats fast, general;
    Image a = render::renderJob(file->root(), 0, options, &fast);
    options.shortcuts = false;
    Image b = render::renderJob(file->root(), 0, options, &general);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(differing, 0u) << script;
    // The short paths were taken: fewer shadow rays traced, some skipped.
    EXPECT_LT(fast.rays.shadow, general.rays.shadow);
    EXPECT_GT(fast.rays.shadowSkipped, 0u);
    EXPECT_EQ(general.rays.shadowSkipped, 0u);
    EXPECT_EQ(fast.rays.primary, general.rays.primary);
}

TEST(Shortcuts, RandomScenesRenderAsOnTheGeneralPath) {
    std::mt19937 rng(18);
    for (int i = 0; i < 6; ++i) expectSamePicture(randomScene(rng, 2 + i % 3, i % 2 == 1));
}

// More than MINOBJECTS primitives: the octree group is kept or dropped whole by its content box.
TEST(Shortcuts, SceneWithAnOctreeRendersAsOnTheGeneralPath) {
    std::mt19937 rng(7);
    expectSamePicture(randomScene(rng, 3, true, "STARTRENDER MINOBJECTS 1"));
}

// The subset of a light's cone holds every primitive a shadow ray towards the light can meet:
// with it, every ray finds what it finds without it.
TEST(Shortcuts, ShadowSubsetHoldsEverythingTheRaysMeet) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::string errors;
    auto file = test::compile(randomScene(rng, 4, true), &errors);
    ASSERT_TRUE(file) << errors;
    const fb::Scene& scene = *file->root().scenes()->Get(0);
    render::SceneGeometry geometry(scene);
    size_t met = 0, skipped = 0, partial = 0, rays = 0;
    for (int i = 0; i < 3000; ++i) {
        glm::vec3 apex(8.0f * u(rng), 0.001f + 2.0f * (u(rng) + 1.0f), 8.0f * u(rng));
        glm::vec3 light(6.0f * u(rng), 4.0f + 3.0f * u(rng), 6.0f * u(rng));
        float radius = 1.5f * (u(rng) + 1.0f);
        const float slack = 1e-4f;
        render::ShadowSubset subset;
        geometry.shadowSubset(apex, slack, light, radius, {}, nullptr, subset);
        skipped += subset.empty();
        partial += !subset.all && subset.planeCount + subset.groupCount < 15;
        glm::vec3 axis = glm::normalize(apex - light);
        glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 e1 = glm::normalize(glm::cross(axis, helper)), e2 = glm::cross(axis, e1);
        for (int k = 0; k < 20; ++k) {
            glm::vec2 q(u(rng), u(rng));
            if (glm::dot(q, q) > 1.0f) continue;
            glm::vec3 target = light + radius * (q.x * e1 + q.y * e2);
            glm::vec3 from = apex + slack * glm::vec3(u(rng), u(rng), u(rng)) / 2.0f;
            float dist = glm::length(target - from);
            render::Ray ray{from, (target - from) / dist};
            render::TraceCounters c;
            render::Hit all, some;
            bool a = geometry.intersect(ray, 0.0f, dist, {}, all, c);
            bool b = geometry.intersect(ray, 0.0f, dist, {}, some, c, nullptr, &subset);
            ++rays;
            met += a;
            ASSERT_EQ(a, b);
            if (a) {
                EXPECT_EQ(all.t, some.t);
                EXPECT_TRUE(all.primitive == some.primitive);
            }
        }
    }
    EXPECT_GT(met, rays / 20);
    EXPECT_GT(skipped, 100u);
    EXPECT_GT(partial, 1000u);
}

} // namespace
} // namespace rs
