// math: actors (docs/animation.md). An actor has three tracks of keys — position, alignment
// (Euler angles in degrees), size — and moves whatever is bound to it rigidly: everything is
// defined in world coordinates at time 0 and follows the actor's change since then.
//
// A track's value at time t (docs/animation.md, "Tracks"): the key whose interval [from, to]
// contains t (the most recently added if several), or else the key with the latest end at or before
// t. If t is before that key's end, the value runs from the value of the latest key that ended at
// or before t (held through any gap) to the key's value, over the key's interval; otherwise it is
// the key's value. The first key of each track is the actor's initial value over [0, 0].
//
// SPLINE keys (promised by the 1.25 manual, never done by the original) run along a cubic
// Hermite curve instead of a straight line: it passes through every key, and its slope at a key
// is the Catmull-Rom slope between the neighbouring keys when motion continues there, and
// zero where the track holds still before or after. So the motion is C1: smooth through the
// keys, easing in and out of holds.
#pragma once

#include <cstddef>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace rs {

struct Key {
    double from = 0.0, to = 0.0;
    glm::dvec3 value{0.0};
    bool spline = false;
};

// The value of a track at time t (t ≥ 0). An empty track is zero.
glm::dvec3 trackValue(std::span<const Key> track, double t);

// Where an actor has moved its things between time 0 and time t: world(t) = linear·world(0) +
// translation, with linear = R(align(t) − align(0)) · S(size(t) ⊘ size(0)) (the difference of
// Euler angles, as the original) and the pivot at the actor's position.
struct ActorMotion {
    glm::dmat3 linear{1.0};
    glm::dvec3 translation{0.0};
    glm::dmat3 rotation{1.0}; // R alone, for directions that turn but do not stretch
    glm::dvec3 scale{1.0};    // size(t) ⊘ size(0)
};

ActorMotion actorMotion(std::span<const Key> position, std::span<const Key> alignment,
                        std::span<const Key> size, double t);

} // namespace rs
