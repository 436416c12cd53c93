// texture::effects says what a texture or brush can do; the compiler trusts it to decide which
// surfaces block light (lib/lower). Random parameters and points check each claim against
// what apply() does.
#include "texture/brush.h"
#include "texture/texture.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace rs::texture {
namespace {

TEST(TextureEffects, NoTextureRaisesAFilterItSaysItCannot) {
    std::mt19937 rng(25);
    std::uniform_real_distribution<float> coordinate(-40.0f, 40.0f), parameter(-300.0f, 300.0f);
    size_t raised = 0, claimedSafe = 0;
    for (int kind = 0; kind <= static_cast<int>(Kind::Hurricane); ++kind) {
        for (int trial = 0; trial < 400; ++trial) {
            Parameters p = defaultParameters(static_cast<Kind>(kind));
            // Half the trials keep the default filter colours, half take random parameters
            // (negative ones too), and some set every filter slot to zero.
            if (trial % 2)
                for (float& v : p) v = parameter(rng);
            if (trial % 3 == 0)
                for (int slot : {6, 7, 8}) p[slot] = 0.0f;
            p[14] = trial % 4 == 0 ? 0.0f : p[14];
            Effects e = effects(static_cast<Kind>(kind), p);
            TextureAxes axes = axesFromAlign(glm::vec3(coordinate(rng), 0, 0),
                                             glm::vec3(coordinate(rng), 0, coordinate(rng)),
                                             glm::vec3(1.0f + std::fabs(coordinate(rng)) / 4));
            for (int k = 0; k < 50; ++k) {
                glm::vec3 at(coordinate(rng), coordinate(rng), coordinate(rng));
                float in = (k % 2) ? 0.0f : 1e-6f;
                Patch patch;
                patch.diffuse = glm::vec3(0.5f);
                patch.transpar = glm::vec3(in);
                Patch before = patch;
                apply(static_cast<Kind>(kind), p, axes, at, patch);
                bool up = false;
                for (int c = 0; c < 3; ++c)
                    up = up || patch.transpar[c] > std::max(before.transpar[c], 0.0f);
                raised += up;
                if (!e.filter) {
                    ++claimedSafe;
                    EXPECT_FALSE(up) << "kind " << kind << " trial " << trial;
                }
                if (!e.normal) {
                    EXPECT_EQ(patch.normal, before.normal) << "kind " << kind;
                }
            }
        }
    }
    // Both answers occur, so neither branch of the check is empty.
    EXPECT_GT(raised, 1000u);
    EXPECT_GT(claimedSafe, 1000u);
}

TEST(TextureEffects, OnlyFilterBrushesLetLightThroughAndOnlyAltitudeBends) {
    EXPECT_TRUE(effects(BrushType::Filter).filter);
    EXPECT_TRUE(effects(BrushType::Altitude).normal);
    for (BrushType t : {BrushType::Color, BrushType::Reflect, BrushType::Specular}) {
        EXPECT_FALSE(effects(t).filter);
        EXPECT_FALSE(effects(t).normal);
    }
    // A filter brush sets transpar to the picture's colour.
    const uint8_t pixel[3] = {200, 100, 50};
    BrushImageView image{1, 1, 3, pixel};
    Brush brush;
    brush.type = BrushType::Filter;
    brush.axes = axesFromAlign(glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f));
    Patch patch;
    applyBrushAt(brush, image, {0.5, 0.5}, patch);
    EXPECT_GT(patch.transpar.r, 0.5f);
}

} // namespace
} // namespace rs::texture
