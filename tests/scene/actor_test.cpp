// Actor tracks (docs/animation.md, "Tracks") and the actor commands.
#include "base/error_codes.h"
#include "compiler/compiler.h"
#include "math/keyframes.h"

#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

namespace rs {
namespace {

Key key(double from, double to, double value, bool spline = false) {
    return {from, to, glm::dvec3(value, 0, 0), spline};
}

double at(const std::vector<Key>& track, double t) {
    return trackValue(track, t).x;
}

// The rule of docs/animation.md, "Tracks", written again here from its text, for random tracks.
double specRule(const std::vector<Key>& track, double t) {
    const Key* e = nullptr;
    for (const Key& k : track)
        if (k.from <= t && t <= k.to) e = &k;
    auto latestEnded = [&](double time) {
        const Key* b = nullptr;
        for (const Key& k : track)
            if (k.to <= time && (!b || k.to >= b->to)) b = &k;
        return b;
    };
    if (!e) e = latestEnded(t);
    if (t < e->to) {
        const Key* b = latestEnded(t);
        return b->value.x + (t - e->from) / (e->to - e->from) * (e->value.x - b->value.x);
    }
    return e->value.x;
}

TEST(ActorTrack, HoldsBeforeBetweenAndAfterKeys) {
    // Initial 1 over [0,0]; to 5 over [2,4]; a gap; to 3 over [6,8].
    std::vector<Key> track{key(0, 0, 1), key(2, 4, 5), key(6, 8, 3)};
    EXPECT_DOUBLE_EQ(at(track, 0), 1);
    EXPECT_DOUBLE_EQ(at(track, 1), 1) << "before the first key starts, the initial value holds";
    EXPECT_DOUBLE_EQ(at(track, 2), 1) << "a key starts from the value held before it";
    EXPECT_DOUBLE_EQ(at(track, 3), 3);
    EXPECT_DOUBLE_EQ(at(track, 4), 5);
    EXPECT_DOUBLE_EQ(at(track, 5), 5) << "held through the gap";
    EXPECT_DOUBLE_EQ(at(track, 7), 4) << "then from 5 towards 3, starting at the key's own FROM";
    EXPECT_DOUBLE_EQ(at(track, 8), 3);
    EXPECT_DOUBLE_EQ(at(track, 100), 3) << "after every key, the last value holds";
}

TEST(ActorTrack, OverlappingKeysTheNewestWins) {
    // [0,10] towards 10, then a later key [4,6] towards -2 that overlaps it.
    std::vector<Key> track{key(0, 0, 0), key(0, 10, 10), key(4, 6, -2)};
    EXPECT_DOUBLE_EQ(at(track, 2), 2);
    // At 5 the newer key governs; the latest key ended by 5 is the initial one (0).
    EXPECT_DOUBLE_EQ(at(track, 5), 0 + 0.5 * (-2 - 0));
    EXPECT_DOUBLE_EQ(at(track, 6), -2);
    // At 8 only the first key contains t; the latest ended is the second (-2 at 6).
    EXPECT_DOUBLE_EQ(at(track, 8), -2 + 0.8 * (10 - -2));
    EXPECT_DOUBLE_EQ(at(track, 10), 10);
}

TEST(ActorTrack, AgreesWithTheSpecRuleEverywhere) {
    uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 33) / double(1ull << 31);
    };
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<Key> track{key(0, 0, next() * 10)};
        int keys = 1 + trial % 6;
        for (int k = 0; k < keys; ++k) {
            double a = std::floor(next() * 20), b = a + std::floor(next() * 6);
            track.push_back(key(a, b, next() * 20 - 10));
        }
        for (double t = 0; t <= 30; t += 0.25)
            EXPECT_NEAR(at(track, t), specRule(track, t), 1e-9) << "trial " << trial << " t " << t;
    }
}

TEST(ActorTrack, SplinePassesThroughEveryKeyAndIsSmooth) {
    std::vector<Key> track{key(0, 0, 0), key(0, 2, 4, true), key(2, 5, 1, true), key(5, 6, 7, true),
                           key(6, 9, 2, true)};
    // Through every key.
    for (const Key& k : track) EXPECT_NEAR(at(track, k.to), k.value.x, 1e-12);
    // C1: the slope just before and just after each inner key agree.
    const double h = 1e-6;
    for (double join : {2.0, 5.0, 6.0}) {
        double left = (at(track, join) - at(track, join - h)) / h;
        double right = (at(track, join + h) - at(track, join)) / h;
        EXPECT_NEAR(left, right, 1e-3) << "at " << join;
        EXPECT_GT(std::abs(left), 0.1) << "the motion continues through " << join;
    }
    // It eases out of the start and into the final hold (zero slope there).
    EXPECT_NEAR((at(track, h) - at(track, 0)) / h, 0.0, 1e-3);
    EXPECT_NEAR((at(track, 9) - at(track, 9 - h)) / h, 0.0, 1e-3);
    EXPECT_DOUBLE_EQ(at(track, 12), 2);
    // Not the straight line a LINEAR key would give.
    std::vector<Key> linear = track;
    for (Key& k : linear) k.spline = false;
    EXPECT_GT(std::abs(at(track, 3.5) - at(linear, 3.5)), 0.1);
}

TEST(ActorMotion, MovesRigidlyAboutTheActorsPosition) {
    std::vector<Key> position{{0, 0, {1, 0, 0}, false}, {0, 2, {3, 0, 0}, false}};
    std::vector<Key> alignment{{0, 0, {0, 0, 0}, false}, {0, 2, {0, 0, 90}, false}};
    std::vector<Key> size{{0, 0, {1, 1, 1}, false}, {0, 2, {2, 2, 2}, false}};
    ActorMotion m = actorMotion(position, alignment, size, 2.0);
    // A point one unit above the actor at time 0 ends up two units (size 2), turned by Rz(90),
    // from the actor's new position (3,0,0). Rz(90) turns +y into −x
    // (docs/animation.md, "Rotations (ALIGN)").
    glm::dvec3 p = m.linear * glm::dvec3(1, 1, 0) + m.translation;
    EXPECT_NEAR(p.x, 1, 1e-12);
    EXPECT_NEAR(p.y, 0, 1e-12);
    glm::dvec3 actor = m.linear * glm::dvec3(1, 0, 0) + m.translation;
    EXPECT_NEAR(actor.x, 3, 1e-12) << "the actor's own position follows its track";
}

struct Compiled {
    std::optional<scene::Program> program;
    std::vector<Diagnostic> diagnostics;
};

Compiled compile(const std::string& text) {
    std::ostringstream out;
    DiagnosticEngine diags(&out);
    SourceManager sources;
    Compiled c;
    c.program = compileText(sources, "a.ray", text, diags);
    c.diagnostics = diags.all();
    return c;
}

TEST(ActorCommands, KeysAndBindings) {
    Compiled c = compile(
        "NEWACTOR spin <1,2,3> <0,90,0> <1,1,2>\nPOSITION 0 5 <4,5,6>\nALIGNMENT 1 2 <0,0,45> "
        "SPLINE\n"
        "SIZE 0 1 <2,2,2> linear\nNEWSURFACE s\nIMTEXTURE checker.itx ACTOR spin\n"
        "SPHERE s <0,0,0> 1 ACTOR=spin\nSPHERE s <5,0,0> 1\nTRIANGLE s <0,0,0> <1,0,0> <0,1,0> "
        "ACTOR spin\n"
        "PLANE s ACTOR spin\nPOINTLIGHT <0,5,0> ACTOR spin\nSPOTLIGHT <0,5,0> LOOKP_ACTOR spin\n"
        "SETCAMERA <0,0,-10> POSACTOR spin VIEWACTOR spin\nSTARTRENDER FROM 0 TO 1\n");
    ASSERT_TRUE(c.program);
    const scene::Scene& s = c.program->scenes[0];
    ASSERT_EQ(s.actors.size(), 1u);
    const scene::Actor& a = s.actors[0];
    ASSERT_EQ(a.position.size(), 2u);
    EXPECT_EQ(a.position[0].value, glm::vec3(1, 2, 3)) << "the initial pose over [0,0]";
    EXPECT_EQ(a.position[1].to, 5.0f);
    EXPECT_TRUE(a.alignment[1].spline);
    EXPECT_FALSE(a.size[1].spline);
    EXPECT_EQ(s.group.spheres.size(), 1u) << "the unbound sphere stays static";
    ASSERT_EQ(s.actorGroups.size(), 1u);
    EXPECT_EQ(s.actorGroups[0].actor, 0u);
    EXPECT_EQ(s.actorGroups[0].spheres.size(), 1u);
    EXPECT_EQ(s.actorGroups[0].triangles.size(), 1u);
    EXPECT_EQ(s.planes[0].actor, 0u);
    EXPECT_EQ(s.lights[0].actor, 0u);
    EXPECT_EQ(s.lights[1].lookActor, 0u);
    EXPECT_EQ(s.surfaces[0].textures[0].actor, 0u);
    EXPECT_EQ(c.program->jobs[0].camera.positionActor, 0u);
    EXPECT_EQ(c.program->jobs[0].timeTo, 1.0f);
}

TEST(ActorCommands, Errors) {
    auto firstCode = [](const std::string& text) {
        Compiled c = compile(text);
        for (const Diagnostic& d : c.diagnostics)
            if (d.severity == Severity::Error) return d.code;
        return -1;
    };
    EXPECT_EQ(firstCode("POSITION 0 1 <0,0,0>\n"), err::kActorUndefined);
    EXPECT_EQ(firstCode("NEWSURFACE s\nSPHERE s <0,0,0> 1 ACTOR ghost\n"), err::kActorUndefined);
    EXPECT_EQ(firstCode("NEWACTOR a\nPOSITION 2 1 <0,0,0>\n"), err::kTimeInterval);
    EXPECT_EQ(firstCode("NEWACTOR a\nPOSITION -1 1 <0,0,0>\n"), err::kTimeInterval);
    EXPECT_EQ(firstCode("NEWACTOR a\nPOSITION 0 1 <0,0,0> BEZIER\n"), err::kInterpolation);
    EXPECT_EQ(firstCode("NEWACTOR a\nSIZE 0 1 <1,0,1>\n"), err::kVector);
    EXPECT_EQ(firstCode("NEWACTOR a <0,0,0> <0,0,0> <0,1,1>\n"), err::kVector);
}

} // namespace
} // namespace rs
