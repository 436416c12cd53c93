#include "texture/texture.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace rs::texture {
namespace {

constexpr double kTolerance = 1e-6;

Patch objectPatch() {
    Patch patch;
    patch.normal = {0.0f, 0.0f, 1.0f};
    patch.diffuse = {0.2f, 0.4f, 0.6f};
    patch.reflect = {0.1f, 0.2f, 0.3f};
    patch.transpar = {0.05f, 0.1f, 0.15f};
    patch.specular = {0.5f, 0.5f, 0.5f};
    patch.difftrans = {0.25f, 0.25f, 0.25f};
    return patch;
}

void expectNear(const glm::vec3& actual, const glm::dvec3& expected, const char* what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], kTolerance) << what << "[" << i << "]";
}

void expectSame(const glm::vec3& actual, const glm::vec3& expected, const char* what) {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(actual[i], expected[i]) << what << "[" << i << "]";
}

Parameters params(std::initializer_list<float> given) {
    Parameters p{};
    std::size_t i = 0;
    for (float v : given) p[i++] = v;
    return p;
}

// Parameters whose colour slots (1-based `first`) are distinct per channel group.
Parameters colourParams(Kind kind, int first) {
    Parameters p = defaultParameters(kind);
    const float values[9] = {255, 128, 0, 10, 20, 30, 200, 100, 50};
    for (int i = 0; i < 9; ++i) p[first - 1 + i] = values[i];
    return p;
}

glm::dvec3 colourOf(const Parameters& p, int slot) {
    return glm::dvec3(p[slot - 1], p[slot], p[slot + 1]) / 255.0;
}

// w·value + (1 − w)·param for all three colour groups starting at `first`.
void expectBlend(const Patch& actual, const Patch& object, double w, const Parameters& p,
                 int first) {
    expectNear(actual.diffuse, w * glm::dvec3(object.diffuse) + (1 - w) * colourOf(p, first),
               "diffuse");
    expectNear(actual.reflect, w * glm::dvec3(object.reflect) + (1 - w) * colourOf(p, first + 3),
               "reflect");
    expectNear(actual.transpar, w * glm::dvec3(object.transpar) + (1 - w) * colourOf(p, first + 6),
               "transpar");
    expectSame(actual.specular, object.specular, "specular");
    expectSame(actual.difftrans, object.difftrans, "difftrans");
}

Patch applied(Kind kind, const Parameters& p, const TextureAxes& axes, glm::vec3 hit) {
    Patch patch = objectPatch();
    apply(kind, p, axes, hit, patch);
    return patch;
}

bool unchanged(const Patch& a, const Patch& b) {
    return std::memcmp(&a, &b, sizeof(Patch)) == 0;
}

std::vector<glm::vec3> samplePoints(int count, float range, std::uint32_t seed) {
    std::vector<glm::vec3> points;
    for (int i = 0; i < count; ++i) {
        glm::vec3 p;
        for (int k = 0; k < 3; ++k) {
            seed = seed * 1664525u + 1013904223u;
            p[k] = range * (static_cast<float>(seed >> 8) / 8388608.0f - 1.0f);
        }
        points.push_back(p);
    }
    return points;
}

TEST(TextureNames, KindFromFileName) {
    EXPECT_EQ(kindFromFileName("/textures/checker.itx"), Kind::Checker);
    EXPECT_EQ(kindFromFileName("checker.itx"), Kind::Checker);
    EXPECT_EQ(kindFromFileName("CHECKER"), Kind::Checker);
    EXPECT_EQ(kindFromFileName("Wood.ITX"), Kind::Wood);
    EXPECT_EQ(kindFromFileName("imagine:textures/marble.itx"), Kind::Marble);
    EXPECT_EQ(kindFromFileName("work:bump.itx"), Kind::Bump);
    EXPECT_EQ(kindFromFileName("C:\\raystorm\\textures\\stars.itx"), Kind::Stars);
    EXPECT_EQ(kindFromFileName("../textures/fire.itx"), Kind::Fire);
    EXPECT_EQ(kindFromFileName("hurricane.rtx"), Kind::Hurricane);
    EXPECT_EQ(kindFromFileName("radial"), Kind::Radial);
    EXPECT_EQ(kindFromFileName("/a.b/linear.itx"), Kind::Linear);
    for (std::string_view unknown : {"frogskin.itx", "", ".itx", "checkers.itx", "check",
                                     "checker.itx.bak", "textures/", "/textures/checker.itx/"})
        EXPECT_FALSE(kindFromFileName(unknown)) << unknown;
}

TEST(TextureNames, KnownNamesRoundTrip) {
    auto names = knownTextureNames();
    ASSERT_EQ(names.size(), 9u);
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(kindFromFileName(names[i]), static_cast<Kind>(i));
        EXPECT_EQ(textureName(static_cast<Kind>(i)), names[i]);
    }
}

TEST(TextureParameters, CountsAndDefaults) {
    struct Expected {
        Kind kind;
        unsigned count;
        Parameters defaults;
    };
    const Expected table[] = {
        {Kind::Checker, 9, params({})},
        {Kind::Linear, 9, params({})},
        {Kind::Radial, 11, params({0, 1})},
        {Kind::Wood, 11, params({0, 0, 255, 0, 0, 0, 0, 0, 0, 7, 7})},
        {Kind::Marble, 10, params({0, 0, 255, 0, 0, 0, 0, 0, 0, 7})},
        {Kind::Bump, 3, params({1, 1, 1})},
        {Kind::Stars, 4, params({255, 255, 255, 0.01f})},
        {Kind::Fire, 15, params({1, 0, 3, 1, 0.5f, 255, 255, 255, 255, 255, 0, 255, 0, 0, 1})},
        {Kind::Hurricane, 15, params({204, 153, 51, 0, 0, 0, 0, 0, 0, 5, 1, 0.5f, 0.5f, 0.7f, 1})},
    };
    for (const Expected& e : table) {
        EXPECT_EQ(parameterCount(e.kind), e.count) << textureName(e.kind);
        EXPECT_EQ(defaultParameters(e.kind), e.defaults) << textureName(e.kind);
        for (unsigned i = e.count; i < 16; ++i) EXPECT_EQ(defaultParameters(e.kind)[i], 0.0f);
    }
}

TEST(TextureParameters, FewerGivenTakeTheDefaults) {
    const float given[] = {255, 0, 0};
    Parameters p = parametersWithDefaults(Kind::Wood, given);
    EXPECT_EQ(p, params({255, 0, 0, 0, 0, 0, 0, 0, 0, 7, 7}));

    const float fireGiven[] = {2, 0.5f};
    EXPECT_EQ(parametersWithDefaults(Kind::Fire, fireGiven),
              params({2, 0.5f, 3, 1, 0.5f, 255, 255, 255, 255, 255, 0, 255, 0, 0, 1}));

    EXPECT_EQ(parametersWithDefaults(Kind::Stars, std::span<const float>{}),
              defaultParameters(Kind::Stars));

    // By keyword: only P4 (density) given.
    std::optional<float> sparse[16];
    sparse[3] = 0.5f;
    EXPECT_EQ(parametersWithDefaults(Kind::Stars, sparse), params({255, 255, 255, 0.5f}));

    float tooMany[20];
    for (int i = 0; i < 20; ++i) tooMany[i] = static_cast<float>(i);
    Parameters all = parametersWithDefaults(Kind::Bump, tooMany);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(all[i], static_cast<float>(i));
}

TEST(TextureAxesTest, ModuleDefaults) {
    TextureAxes axes;
    EXPECT_EQ(axes.pos, glm::vec3(0.0f));
    EXPECT_EQ(axes.x, glm::vec3(1, 0, 0));
    EXPECT_EQ(axes.y, glm::vec3(0, 1, 0));
    EXPECT_EQ(axes.z, glm::vec3(0, 0, 1));
    EXPECT_EQ(axes.size, glm::vec3(32.0f));
}

TEST(TextureAxesTest, AlignRotatesTheAxesForward) {
    auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-6f; };
    // Rz maps x to (cos, sin) (docs/animation.md, "Rotations (ALIGN)"), so ALIGN <0,0,90> turns
    // x̂ onto world y.
    TextureAxes z90 = axesFromAlign({1, 2, 3}, {0, 0, 90}, {4, 5, 6});
    EXPECT_TRUE(near(z90.x, {0, 1, 0}));
    EXPECT_TRUE(near(z90.y, {-1, 0, 0}));
    EXPECT_TRUE(near(z90.z, {0, 0, 1}));
    EXPECT_EQ(z90.pos, glm::vec3(1, 2, 3));
    EXPECT_EQ(z90.size, glm::vec3(4, 5, 6));
    // textures.ray turns fire with ALIGN <−90,0,0>: texture z (the flame axis) becomes world y.
    TextureAxes fireAxes = axesFromAlign({0, 0, 0}, {-90, 0, 0}, {32, 32, 32});
    EXPECT_TRUE(near(fireAxes.z, {0, 1, 0}));
    // Ry has the opposite sense to the usual right-handed one: x goes to (cos, 0, sin).
    TextureAxes y90 = axesFromAlign({0, 0, 0}, {0, 90, 0}, {1, 1, 1});
    EXPECT_TRUE(near(y90.x, {0, 0, 1}));
}

TEST(TextureAxesTest, TextureSpacePointIsRelativeToTheAxesAndNotScaled) {
    TextureAxes axes = axesFromAlign({1, 2, 3}, {30, 45, 60}, {2, 3, 4});
    glm::vec3 hit = axes.pos + 3.0f * axes.x + 5.0f * axes.y - 7.0f * axes.z;
    glm::dvec3 h = textureSpacePoint(axes, hit);
    EXPECT_NEAR(h.x, 3.0, 1e-5);
    EXPECT_NEAR(h.y, 5.0, 1e-5);
    EXPECT_NEAR(h.z, -7.0, 1e-5);
}

TEST(Checker, OddCellsTakeTheParameterColours) {
    Parameters p = colourParams(Kind::Checker, 1);
    TextureAxes axes; // size 32
    Patch object = objectPatch();
    auto expectSet = [&](glm::vec3 hit) {
        Patch patch = applied(Kind::Checker, p, axes, hit);
        expectNear(patch.diffuse, colourOf(p, 1), "diffuse");
        expectNear(patch.reflect, colourOf(p, 4), "reflect");
        expectNear(patch.transpar, colourOf(p, 7), "transpar");
        expectSame(patch.normal, object.normal, "normal");
    };
    // ⌊p.x⌋ + ⌊p.y⌋ + ⌊p.z⌋ with p = hit / 32.
    EXPECT_TRUE(unchanged(applied(Kind::Checker, p, axes, {16, 16, 16}), object));   // 0
    EXPECT_TRUE(unchanged(applied(Kind::Checker, p, axes, {-16, -16, 16}), object)); // −2
    EXPECT_TRUE(unchanged(applied(Kind::Checker, p, axes, {40, 40, 16}), object));   // 2
    expectSet({48, 16, 16});                                                         // 1
    expectSet({-16, 16, 16});                                                        // −1
    expectSet({40, 40, 100});                                                        // 5
    expectSet({-1, -1, -1});                                                         // −3

    // The cell size follows SIZE and the cells follow POS.
    TextureAxes small;
    small.pos = {0.5f, 0, 0};
    small.size = {1, 1, 1};
    EXPECT_TRUE(unchanged(applied(Kind::Checker, p, small, {1.0f, 0.5f, 0.5f}), object)); // 0
    Patch set = applied(Kind::Checker, p, small, {0.25f, 0.5f, 0.5f});                    // −1
    expectNear(set.diffuse, colourOf(p, 1), "diffuse");

    // Default parameters: odd cells turn black and lose reflect and filter.
    Patch black = applied(Kind::Checker, defaultParameters(Kind::Checker), axes, {48, 16, 16});
    expectSame(black.diffuse, glm::vec3(0.0f), "diffuse");
    expectSame(black.reflect, glm::vec3(0.0f), "reflect");
}

TEST(Checker, FollowsAlignedAxes) {
    Parameters p = colourParams(Kind::Checker, 1);
    TextureAxes axes = axesFromAlign({0, 0, 0}, {0, 0, 90}, {32, 32, 32});
    Patch object = objectPatch();
    // x̂ = world y, ŷ = −world x: world (−16, 48, 16) is p = (1.5, 0.5, 0.5), odd.
    Patch patch = applied(Kind::Checker, p, axes, {-16, 48, 16});
    expectNear(patch.diffuse, colourOf(p, 1), "diffuse");
    // World (48, 16, 16) is p = (0.5, −1.5, 0.5): −2, even.
    EXPECT_TRUE(unchanged(applied(Kind::Checker, p, axes, {48, 16, 16}), object));
}

TEST(Linear, BlendsAlongTextureYOverOneAxisLength) {
    Parameters p = colourParams(Kind::Linear, 1);
    TextureAxes axes;
    axes.pos = {0, 10, 0};
    axes.size = {32, 8, 32};
    Patch object = objectPatch();
    EXPECT_TRUE(unchanged(applied(Kind::Linear, p, axes, {0, 10, 0}), object)); // h.y = 0
    EXPECT_TRUE(unchanged(applied(Kind::Linear, p, axes, {0, 3, 5}), object));  // h.y < 0
    expectBlend(applied(Kind::Linear, p, axes, {0, 18, 0}), object, 0.0, p, 1); // h.y = s.y
    expectBlend(applied(Kind::Linear, p, axes, {7, 30, -4}), object, 0.0, p, 1);
    for (double hy : {1.0, 2.0, 4.0, 6.5}) {
        double w = 1.0 - hy / 8.0;
        expectBlend(applied(Kind::Linear, p, axes, {3, static_cast<float>(10 + hy), 2}), object, w,
                    p, 1);
    }
}

TEST(Radial, BlendsBetweenRadiiInWorldUnits) {
    Parameters p = colourParams(Kind::Radial, 3);
    p[0] = 1.0f;
    p[1] = 3.0f;
    Patch object = objectPatch();
    for (glm::vec3 size : {glm::vec3(32.0f), glm::vec3(1.0f), glm::vec3(2, 5, 0.5f)}) {
        TextureAxes axes;
        axes.pos = {1, 1, 1};
        axes.size = size;
        EXPECT_TRUE(unchanged(applied(Kind::Radial, p, axes, {1.5f, 1, 1}), object));
        EXPECT_TRUE(unchanged(applied(Kind::Radial, p, axes, {1, 2, 1}), object)); // r = P1
        expectBlend(applied(Kind::Radial, p, axes, {1, 1, 4}), object, 0.0, p, 3); // r = P2
        expectBlend(applied(Kind::Radial, p, axes, {6, 1, 1}), object, 0.0, p, 3);
        expectBlend(applied(Kind::Radial, p, axes, {1, 3, 1}), object, 0.5, p, 3); // r = 2
        expectBlend(applied(Kind::Radial, p, axes, {1 + 1.2f, 1 + 1.6f, 1}), object,
                    1 - (2.0 - 1) / 2, p, 3);
    }
    // Defaults: start 0, end 1, black.
    Patch patch =
        applied(Kind::Radial, defaultParameters(Kind::Radial), TextureAxes{}, {0.5f, 0, 0});
    expectNear(patch.diffuse, 0.5 * glm::dvec3(object.diffuse), "diffuse");
}

TEST(Wood, MatchesTheSpecBlend) {
    Parameters p = colourParams(Kind::Wood, 1);
    p[9] = 4;     // octaves
    p[10] = 3.5f; // frequency
    TextureAxes axes = axesFromAlign({2, -1, 0.5f}, {10, 20, 30}, {3, 4, 5});
    Patch object = objectPatch();
    for (glm::vec3 hit : samplePoints(200, 20.0f, 1)) {
        glm::dvec3 q = textureSpacePoint(axes, hit) / glm::dvec3(axes.size);
        double g = std::sin(20.0 * turbulence(q, 4) + 3.5 * q.x) + 1.0;
        double w = 1.0 - std::pow(g / 2.0, 0.77);
        expectBlend(applied(Kind::Wood, p, axes, hit), object, w, p, 1);
    }
    // Fractional octave counts are truncated.
    Parameters fractional = p;
    fractional[9] = 4.9f;
    glm::vec3 hit(1.3f, 2.7f, -0.4f);
    EXPECT_TRUE(
        unchanged(applied(Kind::Wood, fractional, axes, hit), applied(Kind::Wood, p, axes, hit)));
}

TEST(Marble, MatchesTheSpecBlend) {
    Parameters p = colourParams(Kind::Marble, 1);
    TextureAxes axes;
    axes.size = {0.5f, 0.5f, 0.5f};
    Patch object = objectPatch();
    for (int octaves : {7, 1, 0}) {
        p[9] = static_cast<float>(octaves);
        for (glm::vec3 hit : samplePoints(100, 3.0f, 2)) {
            glm::dvec3 q = glm::dvec3(hit) / 0.5;
            expectBlend(applied(Kind::Marble, p, axes, hit), object, 1.0 - turbulence(q, octaves),
                        p, 1);
        }
    }
}

TEST(Bump, AddsScaledVectorNoiseToTheNormal) {
    Parameters p = params({0.5f, 2.0f, 1.0f});
    TextureAxes axes;
    axes.size = {0.3f, 0.3f, 0.3f};
    for (glm::vec3 hit : samplePoints(200, 2.0f, 3)) {
        Patch patch = objectPatch();
        patch.normal = glm::normalize(glm::vec3(1, -2, 0.5f));
        glm::dvec3 n0(patch.normal);
        apply(Kind::Bump, p, axes, hit, patch);
        glm::dvec3 d = dnoise(glm::dvec3(hit) / glm::dvec3(axes.size));
        glm::dvec3 expected = glm::normalize(n0 + d * glm::dvec3(0.5, 2.0, 1.0));
        expectNear(patch.normal, expected, "normal");
        expectSame(patch.diffuse, objectPatch().diffuse, "diffuse");
    }
    // Zero amplitudes leave the normal alone.
    Patch flat = applied(Kind::Bump, params({0, 0, 0}), axes, {0.1f, 0.2f, 0.3f});
    expectNear(flat.normal, {0, 0, 1}, "normal");
}

// The stars hash with 64-bit-mantissa long double (x86): accurate to ~1e-4 at the product's
// magnitude of ~10^15, enough to check the library's double-double evaluation.
double starFraction(glm::dvec3 p) {
    long double x =
        (static_cast<long double>(1.23456789) * p.x + static_cast<long double>(98765.4321)) *
        (static_cast<long double>(2.3456789) * p.y + static_cast<long double>(87654.321)) *
        (static_cast<long double>(3.456789) * p.z + static_cast<long double>(76543.21));
    long double f = x - std::trunc(x);
    return static_cast<double>(std::fabs(f));
}

TEST(Stars, HashDecidesAgainstDensity) {
    if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "needs 80-bit long double";
    TextureAxes axes;
    axes.size = {1, 1, 1};
    Parameters p = params({255, 128, 0, 0.3f});
    Patch object = objectPatch();
    int checked = 0;
    for (glm::vec3 hit : samplePoints(3000, 5.0f, 4)) {
        double f = starFraction(glm::dvec3(hit));
        if (std::fabs(f - 0.3) < 1e-3 || f < 1e-3 || f > 1 - 1e-3) continue; // too close to call
        Patch patch = applied(Kind::Stars, p, axes, hit);
        if (f < 0.3) {
            expectNear(patch.diffuse, colourOf(p, 1), "diffuse");
            expectSame(patch.reflect, object.reflect, "reflect");
        } else {
            ASSERT_TRUE(unchanged(patch, object)) << f;
        }
        ++checked;
    }
    EXPECT_GT(checked, 2900);
}

TEST(Stars, DensityIsTheFractionOfStarPoints) {
    TextureAxes axes;
    for (float density : {0.01f, 0.1f, 0.5f}) {
        Parameters p = params({255, 255, 255, density});
        int stars = 0, count = 20000;
        for (glm::vec3 hit : samplePoints(count, 100.0f, 5))
            stars += applied(Kind::Stars, p, axes, hit).diffuse == glm::vec3(1.0f);
        EXPECT_NEAR(static_cast<double>(stars) / count, density, 0.01 + 0.1 * density) << density;
    }
    // Density 0 gives no stars at all.
    for (glm::vec3 hit : samplePoints(1000, 100.0f, 6))
        ASSERT_TRUE(
            unchanged(applied(Kind::Stars, params({255, 255, 255, 0}), axes, hit), objectPatch()));
}

TEST(Fire, AddsFlameColoursRisingAlongTextureZ) {
    Parameters p = defaultParameters(Kind::Fire);
    TextureAxes axes;
    axes.size = {1, 1, 1};
    int below = 0, above = 0, between = 0;
    for (glm::vec3 hit : samplePoints(3000, 1.5f, 7)) {
        Patch object = objectPatch();
        glm::dvec3 q(hit.x, hit.y, std::exp(double(hit.z)));
        double c = std::fabs(1.0 * fbm(q, 1.0, 2.0, 3) + 0.0);
        double v = 0.85 * c + 0.8 * (0.5 - 1.0 * (q.z - 1.0));
        glm::dvec3 bottom(1, 1, 1), middle(1, 1, 0), top(1, 0, 0);
        glm::dvec3 colour, filter;
        if (v < 0) {
            colour = top, filter = glm::dvec3(1.0), ++below;
        } else if (v > 1) {
            colour = bottom, filter = glm::dvec3(0.0), ++above;
        } else {
            colour = top * (1 - v) + middle * (2 * std::min(v, 1 - v)) + bottom * v;
            filter = glm::dvec3(1 - v), ++between;
        }
        Patch patch = applied(Kind::Fire, p, axes, hit);
        expectNear(patch.diffuse, glm::dvec3(object.diffuse) + colour, "diffuse");
        expectNear(patch.transpar, glm::dvec3(object.transpar) + filter, "transpar");
        expectSame(patch.reflect, object.reflect, "reflect");
    }
    EXPECT_GT(below, 100);
    EXPECT_GT(above, 100);
    EXPECT_GT(between, 100);

    // P15 = 0 leaves the filter alone; low z is the white bottom.
    Parameters opaque = p;
    opaque[14] = 0;
    Patch object = objectPatch();
    Patch low = applied(Kind::Fire, opaque, axes, {0.2f, 0.1f, -5.0f});
    expectSame(low.transpar, object.transpar, "transpar");
    Patch high = applied(Kind::Fire, p, axes, {0.2f, 0.1f, 3.0f});
    expectNear(high.diffuse, glm::dvec3(object.diffuse) + glm::dvec3(1, 0, 0), "diffuse");
    expectNear(high.transpar, glm::dvec3(object.transpar) + glm::dvec3(1.0), "transpar");
}

TEST(Fire, UsesItsParameters) {
    Parameters p = params({2, 0.3f, 4, 0.7f, 0.2f, 10, 20, 30, 40, 50, 60, 70, 80, 90, 1});
    TextureAxes axes = axesFromAlign({0, 1, 0}, {-90, 0, 0}, {2, 2, 2});
    for (glm::vec3 hit : samplePoints(500, 3.0f, 8)) {
        Patch object = objectPatch();
        glm::dvec3 pt = textureSpacePoint(axes, hit) / 2.0;
        glm::dvec3 q(pt.x, pt.y, std::exp(pt.z));
        double c = std::fabs(2.0 * fbm(q, 1.0, 2.0, 4) + double(0.3f));
        double v = 0.85 * c + 0.8 * (double(0.2f) - double(0.7f) * (q.z - double(0.7f)));
        glm::dvec3 bottom = colourOf(p, 6), middle = colourOf(p, 9), top = colourOf(p, 12);
        glm::dvec3 colour = v < 0 ? top
                            : v > 1
                                ? bottom
                                : top * (1 - v) + middle * (2 * std::min(v, 1 - v)) + bottom * v;
        double filter = v < 0 ? 1.0 : v > 1 ? 0.0 : 1 - v;
        Patch patch = applied(Kind::Fire, p, axes, hit);
        expectNear(patch.diffuse, glm::dvec3(object.diffuse) + colour, "diffuse");
        expectNear(patch.transpar, glm::dvec3(object.transpar) + glm::dvec3(filter), "transpar");
    }
}

// The hurricane of docs/textures.md written out, on p = h ⊘ size.
struct HurricaneExpectation {
    bool changes;
    double a;
};

HurricaneExpectation hurricaneAt(glm::dvec3 p, double radius, double twist, double offset,
                                 double scale, int octaves) {
    double rho = std::hypot(p.x, p.y), e = 1.0;
    glm::dvec3 q = p;
    if (rho < radius) {
        double angle = twist * 2 * std::numbers::pi * std::pow((radius - rho) / radius, 3);
        q.x = p.x * std::cos(angle) - p.y * std::sin(angle);
        q.y = p.x * std::sin(angle) + p.y * std::cos(angle);
        if (rho < 0.1 * radius) e = std::pow(rho * 10 / radius, 4);
    }
    if (!(e > 0)) return {false, 0};
    return {true, std::fabs(e * (offset + scale * fbm(q, 1, 2, octaves)))};
}

TEST(Hurricane, DefaultsMixTheDiffuseColour) {
    Parameters p = defaultParameters(Kind::Hurricane);
    TextureAxes axes;
    axes.size = {2, 2, 2};
    int eye = 0, inside = 0, outside = 0;
    for (glm::vec3 hit : samplePoints(2000, 3.0f, 9)) {
        glm::dvec3 q = glm::dvec3(hit) / 2.0;
        double rho = std::hypot(q.x, q.y);
        eye += rho < 0.1, inside += rho >= 0.1 && rho < 1, outside += rho >= 1;
        HurricaneExpectation e = hurricaneAt(q, 1, double(0.5f), double(0.5f), double(0.7f), 5);
        Patch object = objectPatch();
        Patch patch = applied(Kind::Hurricane, p, axes, hit);
        ASSERT_TRUE(e.changes);
        expectNear(patch.diffuse,
                   (1 - e.a) * glm::dvec3(object.diffuse) + e.a * glm::dvec3(0.8, 0.6, 0.2),
                   "diffuse");
        expectSame(patch.reflect, object.reflect, "reflect");
        expectSame(patch.transpar, object.transpar, "transpar");
    }
    EXPECT_GT(eye, 2);
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 200);
    // In the eye the effect fades as (ρ·10/R)^4: here ρ = √(0.05² + 0.025²).
    Patch calm = applied(Kind::Hurricane, p, axes, {0.1f, 0.05f, 0.3f});
    HurricaneExpectation e =
        hurricaneAt(glm::dvec3(glm::vec3(0.1f, 0.05f, 0.3f)) / 2.0, 1, 0.5, 0.5, double(0.7f), 5);
    EXPECT_LT(e.a, 0.2);
    expectNear(calm.diffuse,
               (1 - e.a) * glm::dvec3(objectPatch().diffuse) + e.a * glm::dvec3(0.8, 0.6, 0.2),
               "diffuse");
    // The very centre of the eye is calm.
    EXPECT_TRUE(unchanged(applied(Kind::Hurricane, p, axes, {0, 0, 1.5f}), objectPatch()));
}

TEST(Hurricane, ParametersAndChannelMask) {
    Parameters p = params({10, 20, 30, 40, 50, 60, 70, 80, 90, 3, 2, 1.5f, 0.25f, 0.9f, 6});
    TextureAxes axes = axesFromAlign({1, 0, 0}, {0, 30, 0}, {1, 1, 3});
    for (glm::vec3 hit : samplePoints(500, 3.0f, 10)) {
        glm::dvec3 q = textureSpacePoint(axes, hit) / glm::dvec3(axes.size);
        HurricaneExpectation e = hurricaneAt(q, 2, 1.5, 0.25, double(0.9f), 3);
        Patch object = objectPatch();
        Patch patch = applied(Kind::Hurricane, p, axes, hit);
        if (!e.changes) {
            ASSERT_TRUE(unchanged(patch, object));
            continue;
        }
        // Mask 6: reflect and filter, not diffuse.
        expectSame(patch.diffuse, object.diffuse, "diffuse");
        expectNear(patch.reflect, (1 - e.a) * glm::dvec3(object.reflect) + e.a * colourOf(p, 4),
                   "reflect");
        expectNear(patch.transpar, (1 - e.a) * glm::dvec3(object.transpar) + e.a * colourOf(p, 7),
                   "transpar");
    }
    Parameters none = p;
    none[14] = 0;
    EXPECT_TRUE(unchanged(applied(Kind::Hurricane, none, axes, {0.7f, 0.2f, 0.1f}), objectPatch()));
}

TEST(Textures, LeaveSpecularAndDifftransAlone) {
    for (std::size_t k = 0; k < knownTextureNames().size(); ++k) {
        Kind kind = static_cast<Kind>(k);
        Parameters p = colourParams(kind, kind == Kind::Radial ? 3 : 1);
        if (kind == Kind::Fire || kind == Kind::Hurricane || kind == Kind::Bump ||
            kind == Kind::Stars)
            p = defaultParameters(kind);
        for (glm::vec3 hit : samplePoints(50, 40.0f, 11)) {
            Patch patch = applied(kind, p, TextureAxes{}, hit);
            expectSame(patch.specular, objectPatch().specular, "specular");
            expectSame(patch.difftrans, objectPatch().difftrans, "difftrans");
        }
    }
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// What every texture keeps, whatever it is given: finite colours, a unit normal, and specular
// and difftrans as they were (only brushes change those).
void expectSane(const Patch& patch, const char* what) {
    EXPECT_TRUE(finite(patch.diffuse) && finite(patch.reflect) && finite(patch.transpar))
        << what << ": non-finite colour";
    EXPECT_TRUE(finite(patch.normal)) << what << ": non-finite normal";
    EXPECT_NEAR(glm::length(patch.normal), 1.0f, 1e-5f) << what;
    expectSame(patch.specular, objectPatch().specular, what);
    expectSame(patch.difftrans, objectPatch().difftrans, what);
}

TEST(Textures, SurviveDegenerateInput) {
    TextureAxes zeroSize;
    zeroSize.size = {0, 0, 0};
    TextureAxes flat; // one axis of length 0, as an actor's size passing through 0 makes it
    flat.size = {32, 0, 32};
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t k = 0; k < knownTextureNames().size(); ++k) {
        Kind kind = static_cast<Kind>(k);
        SCOPED_TRACE(std::string(textureName(kind)));
        const Parameters& p = defaultParameters(kind);
        // A point the texture cannot place leaves the patch as it was.
        for (glm::vec3 hit :
             {glm::vec3(inf, -inf, 1e30f), glm::vec3(nan, 0, 0), glm::vec3(0, -inf, 0)})
            EXPECT_TRUE(unchanged(applied(kind, p, TextureAxes{}, hit), objectPatch()))
                << "a non-finite hit";
        for (glm::vec3 hit : {glm::vec3(1, 2, 3), glm::vec3(0, 0, 0)}) {
            Patch degenerate = applied(kind, p, zeroSize, hit);
            expectSane(degenerate, "axes of length 0");
            expectSane(applied(kind, p, flat, hit), "an axis of length 0");
            // Radial measures in world units and never divides by the axes' lengths.
            if (kind == Kind::Radial)
                EXPECT_TRUE(unchanged(degenerate, applied(kind, p, TextureAxes{}, hit)));
            else
                EXPECT_TRUE(unchanged(degenerate, objectPatch())) << "axes of length 0";
        }
        // Octave counts clamp, so this returns at once; the colours are the parameters'.
        Parameters huge = p;
        huge.fill(1e30f);
        for (glm::vec3 hit : samplePoints(20, 50.0f, 7))
            expectSane(applied(kind, huge, {}, hit), "huge");
        // The same points with sane parameters, for comparison: the texture did act somewhere.
        bool acted = false;
        for (glm::vec3 hit : samplePoints(500, 50.0f, 7)) {
            Patch normal = applied(
                kind, p, TextureAxes{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}, hit);
            expectSane(normal, "ordinary");
            acted = acted || !unchanged(normal, objectPatch());
        }
        EXPECT_TRUE(acted) << "the texture never changed the patch: the checks above prove nothing";
    }
}

// Every output of every texture, as raw bits.
std::vector<unsigned char> evaluateAll(const std::vector<glm::vec3>& hits) {
    std::vector<unsigned char> bits;
    TextureAxes axes = axesFromAlign({0.5f, -1, 2}, {15, 25, 35}, {1.5f, 2, 2.5f});
    for (std::size_t k = 0; k < knownTextureNames().size(); ++k) {
        Kind kind = static_cast<Kind>(k);
        Parameters p =
            kind == Kind::Radial ? params({0.5f, 4, 255, 128, 0}) : defaultParameters(kind);
        for (glm::vec3 hit : hits) {
            Patch patch = applied(kind, p, axes, hit);
            const auto* raw = reinterpret_cast<const unsigned char*>(&patch);
            bits.insert(bits.end(), raw, raw + sizeof patch);
        }
    }
    return bits;
}

TEST(Textures, AreDeterministicAcrossCallsAndThreads) {
    std::vector<glm::vec3> hits = samplePoints(500, 10.0f, 12);
    std::vector<unsigned char> reference = evaluateAll(hits);
    EXPECT_EQ(evaluateAll(hits), reference);
    std::vector<std::vector<unsigned char>> results(4);
    std::vector<std::thread> threads;
    for (auto& result : results)
        threads.emplace_back([&result, &hits] { result = evaluateAll(hits); });
    for (auto& t : threads) t.join();
    for (const auto& result : results) EXPECT_TRUE(result == reference);
}

} // namespace
} // namespace rs::texture
